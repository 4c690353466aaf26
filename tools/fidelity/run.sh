#!/usr/bin/env bash
# Scores pbrender against the Cycles references (tools/fidelity/references.sh) for every
# configuration of configs.txt on every view of views.txt, and prints a markdown table: mean score
# and bright-set score over the views (score.py), HDR-FLIP mean (pbrender compare), and the
# median render time (stages render + filter, from --stats). Not part of CI.
#
#   tools/fidelity/run.sh [--refs DIR] [--spp N] [--runs N] [--only NAME] [--views FILE]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
pbrender="${PBRENDER:-$repo/build/pbrender}"
refs="${HOME}/.cache/pbrender-fidelity"
spp=512 runs=1 only="" views="$here/views.txt"
while [[ $# -gt 0 ]]; do
    case "$1" in
        --refs) refs="$2"; shift ;;
        --spp) spp="$2"; shift ;;
        --runs) runs="$2"; shift ;;
        --only) only="$2"; shift ;;
        --views) views="$2"; shift ;;
        -h|--help) sed -n '2,7p' "${BASH_SOURCE[0]}"; exit 0 ;;
        *) echo "run.sh: unknown option $1" >&2; exit 2 ;;
    esac
    shift
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
trim() { local s="$*"; s="${s#"${s%%[![:space:]]*}"}"; echo "${s%"${s##*[![:space:]]}"}"; }

echo "| configuration | score | bright set | HDR-FLIP mean | render ms (median) |"
echo "| --- | --- | --- | --- | --- |"
grep -v '^#' "$here/configs.txt" | while IFS='|' read -r config flags; do
    config="$(trim "$config")"; flags="$(trim "$flags")"
    [[ -n "$only" && "$config" != "$only" ]] && continue
    scores=() brights=() flips=() times=()
    while IFS='|' read -r view pos target fov model; do
        view="$(trim "$view")" model="$(trim "${model:-DamagedHelmet/glTF/DamagedHelmet.gltf}")"
        ref="$refs/cycles-${spp}spp-$view.exr"
        [[ -f "$ref" ]] || { echo "run.sh: no reference $ref (run references.sh)" >&2; exit 2; }
        out="$work/$view.exr"
        for ((i = 0; i < runs; i++)); do
            # shellcheck disable=SC2086  # flags are words
            "$pbrender" render "$repo/scenes/damaged-helmet.json" --set 'lights=[]' \
                --set "models=[{\"path\": \"models/$model\"}]" \
                --set "camera.position=[$(trim "$pos")]" --set "camera.target=[$(trim "$target")]" \
                --set "camera.fov=$(trim "$fov")" $flags -o "$out" --float --stats "$work/stats.json" 2>/dev/null >/dev/null
            times+=("$(/usr/bin/python3 -c 'import json,sys; s=json.load(open(sys.argv[1]))["stagesMs"]; print(s.get("render",0)+s.get("filter",0))' "$work/stats.json")")
        done
        read -r score bright < <(/usr/bin/python3 "$here/score.py" "$ref" "$out" |
            /usr/bin/python3 -c 'import json,sys; d=json.load(sys.stdin); print(d["score"], d["bright"])')
        oiiotool "$out" --ch R,G,B -o "$work/rgb.exr"  # the reference has no alpha
        flip="$("$pbrender" compare "$ref" "$work/rgb.exr" --flip-mean 1 --json 2>/dev/null |
            /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["flip"]["mean"])')"
        scores+=("$score") brights+=("$bright") flips+=("$flip")
    done < <(grep -v '^#' "$views")
    /usr/bin/python3 - "$config" "${#scores[@]}" "${scores[@]}" "${brights[@]}" "${flips[@]}" "${times[@]}" <<'PY'
import statistics, sys
config, n = sys.argv[1], int(sys.argv[2])
v = [float(x) for x in sys.argv[3:]]
s, b, f, t = v[:n], v[n:2 * n], v[2 * n:3 * n], v[3 * n:]
print(f"| {config} | {statistics.mean(s):.4f} | {statistics.mean(b):.4f} | {statistics.mean(f):.4f} | {statistics.median(t):.0f} |")
PY
done
