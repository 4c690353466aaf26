#!/usr/bin/env bash
# Runs the CI example (docs/ci/render-and-compare.sh) as a CI job would: against goldens of this
# repository it must pass with a JUnit file and an HTML report; with a broken render and a wrong
# golden it must fail with a <failure> and an <error> test case, reports still written.
#   ci_example_test.sh PBRENDER SOURCE_DIR SCRATCH_DIR
set -uo pipefail
exe="$1" src="$2" scratch="$3"
fail() { echo "CI example test FAILED: $*" >&2; exit 1; }
rm -rf "$scratch" && mkdir -p "$scratch/goldens"
cd "$src" || exit 2  # the job renders from the repository, as CI does

# Two goldens of golden/cases.json that need no shared assets, with their exact render arguments.
cp golden/default.exr golden/view-normal.exr "$scratch/goldens/"
cat >"$scratch/jobs.txt" <<JOBS
# name         pbrender render arguments (golden/cases.json: 256x256, 4x MSAA)
default        --validate --width 256 --height 256 --msaa 4
view-normal    --validate --width 256 --height 256 --msaa 4 --view normal
JOBS
PBRENDER="$exe" docs/ci/render-and-compare.sh "$scratch/jobs.txt" "$scratch/goldens" "$scratch/ok" 2>"$scratch/ok.log"
rc=$?
[[ $rc -eq 0 ]] || { cat "$scratch/ok.log" >&2; fail "expected exit 0, got $rc"; }
grep -q 'tests="2" failures="0" errors="0"' "$scratch/ok/junit.xml" || fail "JUnit: $(head -3 "$scratch/ok/junit.xml")"
grep -q '<testcase name="default.exr" classname="renders"' "$scratch/ok/junit.xml" || fail "JUnit names"
grep -q 'PASS' "$scratch/ok/report.html" || fail "report.html"
[[ -f "$scratch/ok/diff/default.exr.png" ]] || fail "diff image"

# A golden that does not match its render, and a render that fails (bad argument).
cp golden/view-normal.exr "$scratch/goldens/default.exr"
cat >>"$scratch/jobs.txt" <<JOBS
broken         --validate --width 256 --height 256 --tonemap filmic
JOBS
cp golden/default.exr "$scratch/goldens/broken.exr"
PBRENDER="$exe" docs/ci/render-and-compare.sh "$scratch/jobs.txt" "$scratch/goldens" "$scratch/bad" 2>"$scratch/bad.log"
rc=$?
[[ $rc -eq 2 ]] || { cat "$scratch/bad.log" >&2; fail "expected exit 2 (a render failed), got $rc"; }
grep -q 'tests="3" failures="1" errors="1"' "$scratch/bad/junit.xml" || fail "JUnit: $(head -3 "$scratch/bad/junit.xml")"
grep -q 'render of broken failed' "$scratch/bad.log" || fail "the failed render is not reported"
grep -q -- '--tonemap filmic' "$scratch/bad/logs/broken.log" || fail "render log"
grep -q 'FAIL' "$scratch/bad/report.html" && grep -q 'ERROR' "$scratch/bad/report.html" || fail "report.html"
echo "CI example test passed"
