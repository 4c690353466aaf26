#!/usr/bin/env bash
# CPU time (user + sys, all threads) per turntable frame after set-up: the difference between a
# 16-frame and a 4-frame run of scenes/helmet-turntable.json, over 12. Less sensitive than wall
# time to other work on a shared machine; use it to compare variants (extra options are passed on).
#   bench/cpu-per-frame.sh [pbrender render options...]     e.g. --msaa 1, -o-format via EXT=png
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exe="${PBRENDER:-$root/build/pbrender}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cpu() {
  /usr/bin/time -f "%U %S" -o "$work/t.txt" "$exe" -q render "$root/scenes/helmet-turntable.json" \
    --frames "0-$1" -o "$work/f/h_####.${EXT:-png}" "${@:2}"
  awk '{print $1 + $2}' "$work/t.txt"
}
a=$(cpu 3 "$@")
b=$(cpu 15 "$@")
python3 -c "print(f'CPU per frame: {($b - $a) / 12 * 1000:.1f} ms ($*)')"
