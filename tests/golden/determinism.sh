#!/usr/bin/env bash
# determinism.sh PBRENDER WORKDIR CASE THREADS_A THREADS_B
# Renders golden case CASE with LP_NUM_THREADS=THREADS_A (written as a temporary golden under
# WORKDIR, never into golden/), renders it again with LP_NUM_THREADS=THREADS_B and requires the
# two images to be bit-identical (tools/golden-case.sh --exact: threshold 0, fail fraction 0, alpha
# compared). Both renders take the same path as the golden test itself. The temporary golden must
# keep the render's metadata but not pbrender:commit (tools/golden-case.sh --update drops it).
set -uo pipefail
[[ $# -eq 5 ]] || { echo "usage: determinism.sh PBRENDER WORKDIR CASE THREADS_A THREADS_B" >&2; exit 2; }
exe="$1" work="$2" case_name="$3" a="$4" b="$5"
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
rm -rf "$work"
mkdir -p "$work/golden"
LP_NUM_THREADS="$a" "$repo/tools/golden-case.sh" --update --pbrender "$exe" --golden-dir "$work/golden" \
    --results "$work/first" "$case_name" || exit $?
# The update keeps the render's metadata but not pbrender:commit (it would change every commit).
for f in "$work/golden/$case_name".*; do
    [[ "$f" == *.json ]] && continue
    info="$(oiiotool --info -v "$f")" || exit 2
    grep -q "pbrender:scene" <<<"$info" || { echo "FAIL: $f lost the render's metadata" >&2; exit 1; }
    if grep -q "pbrender:commit" <<<"$info"; then
        echo "FAIL: the updated golden $f carries pbrender:commit" >&2
        exit 1
    fi
done
LP_NUM_THREADS="$b" "$repo/tools/golden-case.sh" --exact --pbrender "$exe" --golden-dir "$work/golden" \
    --results "$work/second" "$case_name"
rc=$?
[[ $rc -eq 0 ]] && echo "bit-identical: $case_name rendered with LP_NUM_THREADS=$a and LP_NUM_THREADS=$b"
exit $rc
