#!/usr/bin/env bash
# Turntable throughput: a 72-frame DamagedHelmet turntable at 512², split-sum, 4× MSAA, PNG
# (scenes/helmet-turntable.json), pbrender and — when installed — the three.js peer
# (../shared/peers/three, README there) in the same run, same camera and frame count.
# Prints pbrender's median per-frame cost after set-up with its split (render, readback, encode,
# wait; render and wait on the main thread, readback and encode on the encoder thread, which
# overlaps the next frame's render), the peer's median per-frame cost, and the ratio.
#   bench/turntable-bench.sh [-n RUNS] [-f FRAMES] [extra pbrender render options...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exe="${PBRENDER:-$root/build/pbrender}"
peer="${PEER_THREE:-$root/build/peer-three}"
assets="${PBRENDER_ASSET_ROOT:-$root/../shared/assets}"
runs=1 frames=72
while [[ $# -gt 0 ]]; do
  case "$1" in
    -n) runs="$2"; shift 2 ;;
    -f) frames="$2"; shift 2 ;;
    *) break ;;
  esac
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for i in $(seq 1 "$runs"); do
  /usr/bin/time -f "%e %U %S" -o "$work/time-$i.txt" \
    "$exe" -q render "$root/scenes/helmet-turntable.json" --set "animation.frames=$frames" "$@" \
      -o "$work/pb$i/helmet_####.png" --stats "$work/stats-$i.json"
done
have_peer=0
if [[ -f "$peer/render_three.mjs" && -d "$peer/node_modules" ]] && command -v chromium >/dev/null; then
  have_peer=1
  node "$peer/render_three.mjs" --gl egl \
    --gltf "$assets/models/DamagedHelmet/glTF/DamagedHelmet.gltf" \
    --hdr "$assets/environments/royal_esplanade_1k.hdr" \
    --width 512 --height 512 --cam-pos 0,0.6,4 --cam-target 0,0,0 --vfov 40 --turntable "$frames" \
    --out-png "$work/peer/peer.png" --timing-json "$work/peer.json" > "$work/peer.log" 2>&1 || {
      echo "three.js peer failed:"; tail -5 "$work/peer.log"; have_peer=0; }
else
  echo "three.js peer not installed (see $root/../shared/peers/three/README.md): pbrender only"
fi
python3 - "$work" "$runs" "$frames" "$have_peer" <<'PY'
import json, statistics, sys
work, runs, frames, have_peer = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4] == "1"
med = statistics.median
per_run = []
for i in range(1, runs + 1):
    s = json.load(open(f"{work}/stats-{i}.json"))
    wall, user, system = (float(x) for x in open(f"{work}/time-{i}.txt").read().split())
    rendered = [f for f in s["frames"] if not f["skipped"]][1:]
    per_run.append({
        "frame": med(f["frameMs"] for f in rendered),
        "render": med(f["stagesMs"]["render"] for f in rendered),
        "readback": med(f["stagesMs"]["readback"] for f in rendered),
        "encode": med(f["stagesMs"]["encode"] for f in rendered),
        "wait": med(f["stagesMs"].get("wait", 0.0) for f in rendered),
        "setup": sum(s["stagesMs"].values()), "wall": wall, "cpu": user + system})
    s0 = s
print(f"pbrender: {s0['device']}, {s0['width']}x{s0['height']}, {s0['msaa']}x MSAA, {frames} frames, {runs} run(s)")
for key in ["frame", "render", "readback", "encode", "wait"]:
    print(f"  per frame {key:8s} median {med(r[key] for r in per_run):7.1f} ms")
print(f"  whole process: wall {med(r['wall'] for r in per_run):.1f} s, CPU (user+sys) {med(r['cpu'] for r in per_run):.1f} s; "
      f"first frame incl. set-up {med(r['setup'] for r in per_run):.0f} ms")
ours = med(r["frame"] for r in per_run)
if have_peer:
    p = json.load(open(f"{work}/peer.json"))
    pf = [f["frame_total_ms"] for f in p["frames"][1:]]
    theirs = med(pf)
    print(f"three.js peer: per frame median {theirs:.1f} ms (render {med(f['render_ms'] for f in p['frames'][1:]):.1f}, "
          f"PNG {med(f['png_encode_ms'] for f in p['frames'][1:]):.1f}); set-up {p['setup_ms']:.0f} ms")
    print(f"ratio pbrender / peer per frame: {ours / theirs:.2f} (target <= 0.5)")
PY
