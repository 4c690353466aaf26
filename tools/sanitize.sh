#!/usr/bin/env bash
# tools/sanitize.sh [CTEST ARGS...]: builds the "asan" preset of CMakePresets.json (GCC, -O1 -g,
# AddressSanitizer + LeakSanitizer + UndefinedBehaviorSanitizer) into build-asan/ and runs the whole
# ctest suite under it; extra arguments go to ctest (e.g. `-R Scene` or `-L golden`).
# Every process the suite starts (test binaries, the pbrender subprocesses, scripts) inherits the
# options below. Any report fails the run: a sanitizer error ends its process with exit code 23
# (which no pbrender code path uses, so a test expecting exit 1 or 2 cannot mistake it for its own),
# and every report is also kept in build-asan/sanitizer-logs/, which must be empty at the end — a
# report from a subprocess whose exit code a test does not check still fails the run.
# Not part of tools/test.sh (CI's budget); see README.md "Testing" for its wall time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
tools/install-deps.sh

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake --preset asan "${launcher[@]}" >/dev/null

logs="$root/build-asan/sanitizer-logs"
rm -rf "$logs"
mkdir -p "$logs"
common="halt_on_error=1:exitcode=23:log_path=$logs/report:log_exe_name=1"
# Leaks are checked at every process exit; tools/lsan-suppressions.txt names the third-party
# libraries (Mesa, the Vulkan loader and layer, ...) whose own leaks are not ours to fix.
# intercept_tls_get_addr=0: GCC 12's runtime misreads a dlopen'ed library's dynamic TLS block under
# glibc >= 2.25 as an old-glibc header, and LeakSanitizer's tracer then crashes ("Tracer caught
# signal 11", exit 23) in every process that loaded pbrender-oiio.so (google/sanitizers#1322).
export ASAN_OPTIONS="$common:intercept_tls_get_addr=0:detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$root/tools/lsan-suppressions.txt:print_suppressions=0"
export UBSAN_OPTIONS="$common:print_stacktrace=1:report_error_type=1"

# The build runs each test binary once (gtest test discovery), under the same options.
cmake --build --preset asan -j "${PBRENDER_SANITIZE_JOBS:-2}"

status=0
(cd build-asan && ctest --output-on-failure --timeout 1800 -j "${PBRENDER_SANITIZE_JOBS:-2}" "$@") || status=$?

if compgen -G "$logs/*" >/dev/null; then
  echo "sanitize: sanitizer reports in $logs:" >&2
  for report in "$logs"/*; do
    echo "==> $report" >&2
    cat "$report" >&2
  done
  status=1
fi
[[ $status -eq 0 ]] && echo "sanitize: no sanitizer reports" >&2
exit $status
