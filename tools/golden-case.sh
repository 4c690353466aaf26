#!/usr/bin/env bash
# Renders one golden-image case and compares it with its golden, or (--update) rewrites the golden.
# The ONE implementation of a case: ctest (tests/golden/CMakeLists.txt) and tools/update-goldens.sh
# both run this script, so the test and the update can never render differently.
#
#   tools/golden-case.sh [--update [--accept-changed]] [--exact] [--pbrender EXE] [--results DIR]
#                        [--golden-dir DIR] CASE
#
# --exact replaces the case's tolerance by "bit-identical" (threshold 0, fail fraction 0, alpha
# compared): the determinism tests. --golden-dir reads/writes goldens (and the manifest) in DIR
# instead of golden/ (the case list is always golden/cases.json).
# CASE is a name from golden/cases.json (docs/golden-tests.md). Files go to DIR/CASE/ (default
# build/golden-results/CASE/):
#   check:  candidate.exr|png, render.log, compare.json, junit.xml; on failure also diff.png and
#           report.html (reference | candidate | diff, metrics, toggle), whose path is printed.
#           On success only render.log, compare.json and junit.xml are kept.
#   update: the same render, then (if a golden existed) review.html comparing the old golden with
#           the new render under the case's tolerance; then golden/CASE.exr (or .png), the preview
#           golden/CASE.png and the case's entry in golden/manifest.json are rewritten.
# The render is pinned to the lavapipe device ("--device llvmpipe"), so the goldens mean the same
# on a machine with a GPU. PBRENDER_GOLDEN_DEVICE=NAME renders on another device instead and
# compares with the lavapipe goldens under the looser "crossDeviceTolerance" of cases.json (never
# with --update: the goldens are lavapipe's).
# --update refuses to overwrite a golden the new render differs from beyond the case's tolerance
# ("changed") unless --accept-changed is given; it prints the comparison either way.
# Exit codes: 0 pass (or updated), 1 the comparison or the render failed (or the update was
# refused), 2 usage/setup error,
# 77 skipped (the case needs the shared assets and the asset root is missing; or the case is marked
# skipIfUnsupported and the renderer says the feature is not supported).
set -uo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
update=0
accept_changed=0
exact=0
exe="${PBRENDER:-$repo/build/pbrender}"
results=""
golden_dir="$repo/golden"
case_name=""
while [[ $# -gt 0 ]]; do
    case "$1" in
        --update) update=1 ;;
        --accept-changed) accept_changed=1 ;;
        --exact) exact=1 ;;
        --pbrender) exe="$2"; shift ;;
        --results) results="$2"; shift ;;
        --golden-dir) golden_dir="$2"; shift ;;
        -h|--help) sed -n '2,30p' "${BASH_SOURCE[0]}"; exit 0 ;;
        -*) echo "golden-case: unknown option '$1'" >&2; exit 2 ;;
        *) [[ -z "$case_name" ]] || { echo "golden-case: one CASE only" >&2; exit 2; }; case_name="$1" ;;
    esac
    shift
done
[[ -n "$case_name" ]] || { echo "usage: tools/golden-case.sh [--update] [--pbrender EXE] [--results DIR] CASE" >&2; exit 2; }
[[ -x "$exe" ]] || { echo "golden-case: pbrender executable not found: $exe (build it, or pass --pbrender)" >&2; exit 2; }
[[ -n "$results" ]] || results="$(dirname "$exe")/golden-results"
mkdir -p "$results" && results="$(cd "$results" && pwd)"  # absolute: the render runs from the repo
exe="$(cd "$(dirname "$exe")" && pwd)/$(basename "$exe")"
cases_file="$repo/golden/cases.json"

# --- the case, read by the same CMake code that registers the ctest cases --------------------------
info_file="$(mktemp)"
trap 'rm -f "$info_file"' EXIT
if ! err="$(cmake -DCASES="$cases_file" -DMODE=case -DCASE="$case_name" -DOUT="$info_file" -P "$repo/tests/golden/cases.cmake" 2>&1)"; then
    echo "golden-case: $err" >&2
    exit 2
fi
info="$(cat "$info_file")"
scene="" width="" height="" msaa="" output="" needs_assets=0 skip_unsupported=0 tolerance="" cross_device_tolerance=""
extra=()
while IFS= read -r line; do
    key="${line%%=*}" value="${line#*=}"
    case "$key" in
        scene) scene="$value" ;; width) width="$value" ;; height) height="$value" ;; msaa) msaa="$value" ;;
        output) output="$value" ;; needsAssets) needs_assets="$value" ;;
        skipIfUnsupported) skip_unsupported="$value" ;; tolerance) tolerance="$value" ;;
        crossDeviceTolerance) cross_device_tolerance="$value" ;;
        arg) extra+=("$value") ;;
    esac
done <<<"$info"

out="$results/$case_name"
rm -rf "$out"
mkdir -p "$out" || exit 2

# JUnit for a case that did not get to a comparison (skip or render error); compare writes its own.
junit_other() {  # $1 = skipped|error, $2 = message
    local msg="${2//&/&amp;}"
    msg="${msg//</&lt;}" msg="${msg//>/&gt;}" msg="${msg//\"/&quot;}"
    local body
    if [[ "$1" == skipped ]]; then body="<skipped message=\"$msg\"/>"; else body="<error message=\"$msg\"/>"; fi
    cat >"$out/junit.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<testsuites tests="1" failures="0" errors="$([[ $1 == error ]] && echo 1 || echo 0)" time="0">
  <testsuite name="pbrender golden" tests="1" failures="0" errors="$([[ $1 == error ]] && echo 1 || echo 0)" skipped="$([[ $1 == skipped ]] && echo 1 || echo 0)" time="0">
    <testcase name="$case_name" classname="pbrender.golden" time="0">$body</testcase>
  </testsuite>
</testsuites>
EOF
}

asset_root="${PBRENDER_ASSET_ROOT:-$(cd "$repo/.." && pwd)/shared/assets}"
if [[ "$needs_assets" == 1 && ! -d "$asset_root/models" ]]; then
    msg="SKIP $case_name: needs the shared test assets, but the asset root '$asset_root' has no models/ (set PBRENDER_ASSET_ROOT)"
    echo "$msg"
    junit_other skipped "$msg"
    exit 77
fi

# --- render ------------------------------------------------------------------------------------------
golden_device="llvmpipe"
device="${PBRENDER_GOLDEN_DEVICE:-$golden_device}"
if [[ "$device" != "$golden_device" && $update -eq 1 ]]; then
    echo "golden-case: goldens are rendered on $golden_device; unset PBRENDER_GOLDEN_DEVICE to update" >&2
    exit 2
fi
cmd=("$exe" render)
[[ -n "$scene" ]] && cmd+=("$scene")  # run from the repo: no machine paths in the golden's metadata
# --no-cache: a golden run always exercises the whole IBL pre-computation, never a stale entry.
cmd+=(--validate --no-cache --device "$device" --width "$width" --height "$height" --msaa "$msaa" "${extra[@]}")
candidate="$out/candidate.$output"
cmd+=(-o "$candidate")
[[ "$output" == exr ]] && cmd+=(-o "$out/preview.png")
# The command as recorded in the manifest: repo-relative, executable as plain "pbrender".
shown=(pbrender render)
[[ -n "$scene" ]] && shown+=("$scene")
shown+=(--validate --no-cache --device "$golden_device" --width "$width" --height "$height" --msaa "$msaa" "${extra[@]}" -o "$case_name.$output")
start=$EPOCHREALTIME
(cd "$repo" && "${cmd[@]}") >"$out/render.log" 2>&1
rc=$?
render_s=$(awk "BEGIN { printf \"%.1f\", $EPOCHREALTIME - $start }")
if [[ $rc -ne 0 ]]; then
    if [[ "$skip_unsupported" == 1 && $rc -eq 2 ]] && grep -qiE "not supported|unsupported" "$out/render.log"; then
        msg="SKIP $case_name: the renderer does not support this case yet: $(grep -iE -m1 "not supported|unsupported" "$out/render.log")"
        echo "$msg"
        junit_other skipped "$msg"
        exit 77
    fi
    echo "FAIL $case_name: render exited $rc:" >&2
    printf '  %q' "${cmd[@]}" >&2
    echo >&2
    sed 's/^/  | /' "$out/render.log" >&2
    junit_other error "render exited $rc: $(tail -n 3 "$out/render.log" | tr '\n' ' ')"
    exit 1
fi

golden="$golden_dir/$case_name.$output"
[[ $exact -eq 1 ]] && tolerance='{"threshold": 0, "fail_fraction": 0, "compare_alpha": true}'
if [[ "$device" != "$golden_device" ]]; then
    tolerance="$cross_device_tolerance"
    echo "NOTE $case_name: rendered on '$device', compared with the $golden_device golden under crossDeviceTolerance $tolerance"
fi
printf '%s\n' "$tolerance" >"$out/tolerance.json"

# --- check -------------------------------------------------------------------------------------------
if [[ $update -eq 0 ]]; then
    if [[ ! -f "$golden" ]]; then
        echo "FAIL $case_name: no golden $golden; create it with: tools/update-goldens.sh $case_name" >&2
        junit_other error "no golden image; run tools/update-goldens.sh $case_name"
        exit 1
    fi
    "$exe" compare "$golden" "$candidate" --tolerance "$out/tolerance.json" --diff "$out/diff.png" \
        --report "$out/report.html" --junit "$out/junit.xml" --json >"$out/compare.json" 2>"$out/compare.log"
    rc=$?
    # Name the JUnit test case after the golden case rather than the candidate file.
    sed -i "s|<testcase name=\"candidate.$output\" classname=\"pbrender.compare\"|<testcase name=\"$case_name\" classname=\"pbrender.golden\"|; s|<testsuite name=\"pbrender compare\"|<testsuite name=\"pbrender golden\"|" "$out/junit.xml" 2>/dev/null
    case $rc in
        0)
            echo "PASS $case_name (render ${render_s}s): $(head -n 1 "$out/compare.log")"
            rm -f "$candidate" "$out/preview.png" "$out/diff.png" "$out/report.html"
            exit 0 ;;
        1)
            echo "FAIL $case_name: the render differs from $golden beyond the case's tolerance $tolerance" >&2
            sed 's/^/  /' "$out/compare.log" >&2
            echo "  candidate: $candidate" >&2
            echo "  diff map:  $out/diff.png" >&2
            echo "  report:    $out/report.html" >&2
            echo "  if the change is intended: tools/update-goldens.sh $case_name (review, then commit golden/)" >&2
            exit 1 ;;
        *)
            echo "FAIL $case_name: pbrender compare exited $rc:" >&2
            sed 's/^/  | /' "$out/compare.log" >&2
            exit 1 ;;
    esac
fi

# --- update ------------------------------------------------------------------------------------------
status="new"
if [[ -f "$golden" ]]; then
    "$exe" compare "$golden" "$candidate" --tolerance "$out/tolerance.json" --diff "$out/diff.png" \
        --report "$out/review.html" --json >"$out/compare.json" 2>"$out/compare.log"
    case $? in
        0) if "$exe" compare "$golden" "$candidate" --threshold 0 --fail-fraction 0 >/dev/null 2>&1; then
               status="identical"
           else
               status="within-tolerance"
           fi ;;
        1) status="changed" ;;
        *) status="incomparable" ;;
    esac
    cmake -DJSON="$out/compare.json" -DOUT="$out/summary.txt" -P "$repo/tests/golden/compare_summary.cmake" 2>/dev/null ||
        echo "(no comparison)" >"$out/summary.txt"
    if [[ "$status" == changed || "$status" == incomparable ]] && [[ $accept_changed -eq 0 ]]; then
        echo "REFUSED $case_name: the new render differs from the golden beyond the case's tolerance ($(cat "$out/summary.txt"))" >&2
        sed 's/^/  /' "$out/compare.log" >&2
        echo "  review: $out/review.html" >&2
        echo "  after looking at it, re-run with --accept-changed to overwrite" >&2
        echo "refused" >"$out/update-status"
        exit 1
    fi
else
    echo "new golden" >"$out/summary.txt"
fi
mkdir -p "$golden_dir"
# A golden keeps the render's metadata except pbrender:commit, which changes with every commit
# while the pixels do not. oiiotool copies the pixels as they are (alpha left unassociated).
install_golden() {  # install_golden SOURCE TARGET
    local tmp="$(dirname "$2")/.tmp-$$-$(basename "$2")"
    oiiotool --iconfig oiio:UnassociatedAlpha 1 --nosoftwareattrib "$1" --eraseattrib pbrender:commit \
        -o "$tmp" && mv "$tmp" "$2" || { rm -f "$tmp"; exit 2; }
}
install_golden "$candidate" "$golden"
[[ "$output" == exr ]] && install_golden "$out/preview.png" "$golden_dir/$case_name.png"

json_str() {  # JSON string literal of $1
    local s="${1//\\/\\\\}"
    s="${s//\"/\\\"}"
    s="${s//$'\t'/\\t}"
    s="${s//$'\n'/\\n}"
    printf '"%s"' "$s"
}
version="$("$exe" --version 2>/dev/null | head -n 1)"
# The device and driver that actually rendered it, from the image's own metadata.
metadata="$(oiiotool --info -v "$golden" 2>/dev/null)"
device="$(sed -n 's/^ *pbrender:device: "\(.*\)"$/\1/p' <<<"$metadata" | head -n 1)"
driver="$(sed -n 's/^ *pbrender:driver: "\(.*\)"$/\1/p' <<<"$metadata" | head -n 1)"
args_json="" command_str=""
for a in "${extra[@]}"; do args_json+="${args_json:+, }$(json_str "$a")"; done
for a in "${shown[@]}"; do command_str+="${command_str:+ }$(printf '%q' "$a")"; done
sha="$(sha256sum "$golden" | cut -d' ' -f1)"
entry_file="$out/manifest-entry.json"
cat >"$entry_file" <<EOF
{
  "scene": $(json_str "${scene:-builtin:default}"),
  "args": [$args_json],
  "file": $(json_str "$case_name.$output"),
  "width": $width,
  "height": $height,
  "msaa": $msaa,
  "tolerance": $tolerance,
  "renderer": $(json_str "$version"),
  "device": $(json_str "$device"),
  "driver": $(json_str "$driver"),
  "date": $(json_str "$(date -u +%Y-%m-%dT%H:%M:%SZ)"),
  "sha256": $(json_str "$sha"),
  "command": $(json_str "$command_str")
}
EOF
# Serialised: update-goldens.sh -j N runs several cases at once and each rewrites the manifest.
flock "${TMPDIR:-/tmp}/pbrender-golden-manifest.lock" cmake -DMANIFEST="$golden_dir/manifest.json" \
    -DCASE="$case_name" -DENTRY="$entry_file" -P "$repo/tests/golden/manifest.cmake" || exit 2
echo "UPDATED $case_name ($status): $golden"
[[ -f "$out/review.html" ]] && echo "  review: $out/review.html"
echo "$status" >"$out/update-status"
exit 0
