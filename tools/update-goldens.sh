#!/usr/bin/env bash
# Re-renders golden-image cases and rewrites their goldens (the BLENDER_TEST_UPDATE=1 of pbrender):
#
#   tools/update-goldens.sh [--accept-changed] [--pbrender EXE] [--results DIR] [-j N] [CASE...]
#                                                                                  (no CASE: all)
#
# Each case is rendered by tools/golden-case.sh --update, exactly as the test renders it, into
# golden/CASE.exr (or .png) with the preview golden/CASE.png and its golden/manifest.json entry.
# Before a golden is replaced, the old one is compared with the new render; the run ends by
# writing DIR/index.html: one row per case (identical / within tolerance / changed / new) linking
# each case's review page (reference = old golden | candidate = new | diff, metrics, toggle).
# Review it, look at the previews, then commit golden/. `git checkout golden/` undoes an update.
# A golden the new render differs from beyond its tolerance ("changed") is NOT overwritten unless
# --accept-changed is given: look at its review page first. The run ends with a re-bless report
# (DIR/report.txt: each case's status, FLIP mean and max error) for the commit message; a commit
# that re-blesses goldens after a rendering change must carry it.
# Default EXE: build/pbrender; default DIR: the executable's folder/golden-update.
set -uo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exe="${PBRENDER:-$repo/build/pbrender}"
results=""
jobs=1
accept=()
names=()
while [[ $# -gt 0 ]]; do
    case "$1" in
        --accept-changed) accept=(--accept-changed) ;;
        --pbrender) exe="$2"; shift ;;
        --results) results="$2"; shift ;;
        -j) jobs="$2"; shift ;;
        -j*) jobs="${1#-j}" ;;
        -h|--help) sed -n '2,19p' "${BASH_SOURCE[0]}"; exit 0 ;;
        -*) echo "update-goldens: unknown option '$1'" >&2; exit 2 ;;
        *) names+=("$1") ;;
    esac
    shift
done
[[ -x "$exe" ]] || { echo "update-goldens: pbrender executable not found: $exe (build it, or pass --pbrender)" >&2; exit 2; }
exe="$(cd "$(dirname "$exe")" && pwd)/$(basename "$exe")"
[[ -n "$results" ]] || results="$(dirname "$exe")/golden-update"
mkdir -p "$results"
results="$(cd "$results" && pwd)"

all=()
while IFS= read -r n; do all+=("$n"); done < <(cmake -DCASES="$repo/golden/cases.json" -DMODE=list -P "$repo/tests/golden/cases.cmake")
[[ ${#all[@]} -gt 0 ]] || { echo "update-goldens: no cases in golden/cases.json" >&2; exit 2; }
if [[ ${#names[@]} -eq 0 ]]; then
    names=("${all[@]}")
else
    for n in "${names[@]}"; do
        printf '%s\n' "${all[@]}" | grep -qxF -- "$n" || { echo "update-goldens: no case '$n' in golden/cases.json" >&2; exit 2; }
    done
fi

echo "updating ${#names[@]} golden(s) with $("$exe" --version) into $repo/golden (results: $results)"
accept_flag="${accept[*]:-}"
export repo exe results accept_flag
printf '%s\n' "${names[@]}" | xargs -P "$jobs" -I{} bash -c \
    '"$repo/tools/golden-case.sh" --update $accept_flag --pbrender "$exe" --results "$results/render" "$1" >"$results/$1.log" 2>&1; echo $? >"$results/$1.rc"; cat "$results/$1.log"' _ {}
failed=0
for n in "${names[@]}"; do [[ "$(cat "$results/$n.rc" 2>/dev/null)" == 0 ]] || failed=1; done

# --- review index ------------------------------------------------------------------------------------
index="$results/index.html"
{
    echo '<!DOCTYPE html><html><head><meta charset="utf-8"><title>pbrender golden update</title>'
    echo '<style>body{font-family:sans-serif;margin:1.5em}td,th{padding:.3em .8em;border-bottom:1px solid #ddd;text-align:left}'
    echo '.changed{color:#b00;font-weight:bold}.new{color:#06c;font-weight:bold}.identical{color:#080}img{height:96px;image-rendering:pixelated}</style></head><body>'
    echo "<h1>Golden update: $("$exe" --version)</h1><p>$(date -u +%Y-%m-%dT%H:%M:%SZ). Old golden vs new render under each case's tolerance. Review, then <code>git add golden &amp;&amp; git commit</code>; <code>git checkout golden/</code> undoes.</p>"
    echo '<table><tr><th>case</th><th>status</th><th>new preview</th><th>review</th><th>metrics</th></tr>'
    for n in "${names[@]}"; do
        d="$results/render/$n"
        status="$(cat "$d/update-status" 2>/dev/null || echo failed)"
        review=""
        [[ -f "$d/review.html" ]] && review="<a href=\"render/$n/review.html\">old | new | diff</a>"
        metrics=""
        [[ -f "$d/compare.log" ]] && metrics="$(head -n 1 "$d/compare.log" | sed 's/&/\&amp;/g; s/</\&lt;/g')"
        preview=""
        [[ -f "$repo/golden/$n.png" ]] && preview="<img src=\"data:image/png;base64,$(base64 -w0 "$repo/golden/$n.png")\">"
        echo "<tr><td>$n</td><td class=\"$status\">$status</td><td>$preview</td><td>$review</td><td>$metrics</td></tr>"
    done
    echo '</table></body></html>'
} >"$index"
# --- re-bless report (for the commit message) -------------------------------------------------------
report="$results/report.txt"
{
    echo "Golden re-bless report: $("$exe" --version), device llvmpipe, $(date -u +%Y-%m-%d)"
    echo "old golden vs new render, under each case's tolerance (status, FLIP mean, max error):"
    for n in "${names[@]}"; do
        d="$results/render/$n"
        status="$(cat "$d/update-status" 2>/dev/null || echo failed)"
        [[ "$status" == identical ]] && continue
        printf '  %-34s %-16s %s\n' "$n" "$status" "$(cat "$d/summary.txt" 2>/dev/null)"
    done
    identical=0
    for n in "${names[@]}"; do [[ "$(cat "$results/render/$n/update-status" 2>/dev/null)" == identical ]] && identical=$((identical + 1)); done
    echo "  ($identical of ${#names[@]} cases bit-identical, not listed)"
} >"$report"
echo
cat "$report"
echo
for s in changed refused new within-tolerance identical failed; do
    c=0
    for n in "${names[@]}"; do [[ "$(cat "$results/render/$n/update-status" 2>/dev/null || echo failed)" == "$s" ]] && c=$((c + 1)); done
    [[ $c -gt 0 ]] && echo "  $s: $c"
done
echo "review: $index"
echo "report: $report (paste it into the commit message)"
echo "then: git diff --stat golden/ && git add golden && git commit"
exit $failed
