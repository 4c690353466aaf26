#!/usr/bin/env bash
# A CI job for image regression tests with pbrender (docs/ci.md): render every case of a job
# list, compare the renders with a folder of goldens in one call, and leave the JUnit XML and the
# HTML report in an artifacts folder for the CI system to upload.
#
#   docs/ci/render-and-compare.sh JOBS GOLDEN_DIR ARTIFACT_DIR
#
# JOBS has one case per line, "NAME [pbrender render ARGS...]" ('#' starts a comment), e.g.
#   default        --width 256 --height 256
#   helmet-front   scenes/damaged-helmet.json --set camera.fov=30
# and GOLDEN_DIR holds NAME.exr for each. Renders go to ARTIFACT_DIR/renders/NAME.exr, the reports
# to ARTIFACT_DIR/junit.xml and ARTIFACT_DIR/report.html (diff images to ARTIFACT_DIR/diff/).
# Environment: PBRENDER (the executable, default pbrender), TOLERANCE (a tolerance JSON file,
# docs/compare.md; default: FLIP mean 0.01), SUITE (the JUnit suite name, default renders).
# Exit status: pbrender compare's: 0 all passed, 1 a comparison failed, 2 a render or an input
# failed (a missing render is an <error> test case), 3 passed with warnings.
set -uo pipefail

jobs="${1:?usage: render-and-compare.sh JOBS GOLDEN_DIR ARTIFACT_DIR}"
goldens="${2:?usage: render-and-compare.sh JOBS GOLDEN_DIR ARTIFACT_DIR}"
artifacts="${3:?usage: render-and-compare.sh JOBS GOLDEN_DIR ARTIFACT_DIR}"
pbrender="${PBRENDER:-pbrender}"
mkdir -p "$artifacts/renders" "$artifacts/logs"

# 1. Render. A failing render is logged and the job goes on: compare reports its missing image.
while read -r name args; do
    [[ -z "$name" || "$name" == \#* ]] && continue
    # shellcheck disable=SC2086  # ARGS are words on purpose
    if ! "$pbrender" render $args --no-cache -o "$artifacts/renders/$name.exr" >"$artifacts/logs/$name.log" 2>&1; then
        echo "render of $name failed (log: $artifacts/logs/$name.log)" >&2
    fi
done <"$jobs"

# 2. Compare the folder of renders with the goldens in one call: one JUnit file, one HTML page.
tolerance=(--flip-mean 0.01)
[[ -n "${TOLERANCE:-}" ]] && tolerance=(--tolerance "$TOLERANCE")
"$pbrender" compare "$goldens" "$artifacts/renders" "${tolerance[@]}" --suite "${SUITE:-renders}" \
    --junit "$artifacts/junit.xml" --report "$artifacts/report.html" --diff "$artifacts/diff" \
    --json >"$artifacts/compare.json"
status=$?

# 3. Upload: the CI system collects $artifacts (see docs/ci.md for GitHub Actions and GitLab).
echo "pbrender compare exited $status; JUnit: $artifacts/junit.xml, report: $artifacts/report.html" >&2
exit $status
