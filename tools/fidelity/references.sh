#!/usr/bin/env bash
# Renders the Cycles references of tools/fidelity/views.txt (or --views FILE; 512², 512 spp unless
# --spp) into OUT_DIR (default ~/.cache/pbrender-fidelity), skipping those already there. Not part
# of CI: needs `apt-get install blender` and ../shared (the peer script and the assets).
#
#   tools/fidelity/references.sh [--spp N] [--out DIR] [--views FILE]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
shared="${PBRENDER_SHARED:-$repo/../shared}"
assets="${PBRENDER_ASSET_ROOT:-$shared/assets}"
out="${HOME}/.cache/pbrender-fidelity"
spp=512
views="$here/views.txt"
while [[ $# -gt 0 ]]; do
    case "$1" in
        --spp) spp="$2"; shift ;;
        --out) out="$2"; shift ;;
        --views) views="$2"; shift ;;
        -h|--help) sed -n '2,7p' "${BASH_SOURCE[0]}"; exit 0 ;;
        *) echo "references.sh: unknown option $1" >&2; exit 2 ;;
    esac
    shift
done
command -v blender >/dev/null || { echo "references.sh: blender not found (apt-get install blender)" >&2; exit 2; }
mkdir -p "$out"
grep -v '^#' "$views" | while IFS='|' read -r name pos target fov model; do
    name="$(echo $name)"; pos="$(echo $pos)"; target="$(echo $target)"; fov="$(echo $fov)"
    model="$(echo ${model:-DamagedHelmet/glTF/DamagedHelmet.gltf})"
    ref="$out/cycles-${spp}spp-$name.exr"
    [[ -f "$ref" ]] && { echo "have $ref"; continue; }
    echo "rendering $ref"
    blender -b --factory-startup --python "$shared/peers/blender/render_blender.py" -- \
        --engine cycles --spp "$spp" \
        --gltf "$assets/models/$model" \
        --hdr "$assets/environments/royal_esplanade_1k.hdr" \
        --width 512 --height 512 --cam-pos "$pos" --cam-target "$target" --vfov "$fov" \
        --out-exr "$ref.tmp.exr" --timing-json "$out/cycles-${spp}spp-$name.json" >"$out/$name.log" 2>&1 ||
        { echo "references.sh: blender failed, see $out/$name.log" >&2; exit 1; }
    mv "$ref.tmp.exr" "$ref"
done
