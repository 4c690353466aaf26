#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang + ASan + UBSan, in build-fuzz/) and runs each one,
# or those named, for a bounded time, one after the other on one core. docs/fuzzing.md.
#   tools/fuzz.sh [--time SECONDS] [--build-only] [scene|gltf|image|compare ...]
# Environment: FUZZ_TIME (seconds per target, default 600), FUZZ_RSS_MB (2048), FUZZ_TIMEOUT
# (seconds per input, 10), FUZZ_MAX_LEN (bytes per input, 65536), FUZZ_JOBS (build parallelism,
# 2), FUZZ_OUT (findings and logs, build-fuzz/fuzz-out), FUZZ_ARGS (more libFuzzer flags, e.g.
# "-fork=1 -ignore_crashes=1" to go on after a finding), PBRENDER_ASSET_ROOT (seed models).
# Exit status: 0 no finding, 1 a target found something (see FUZZ_OUT/TARGET/), 2 bad usage.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

all_targets=(scene gltf image compare)
seconds="${FUZZ_TIME:-600}"
build_only=0
targets=()
while (($#)); do
  case "$1" in
    --time) seconds="$2"; shift 2 ;;
    --build-only) build_only=1; shift ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    scene|gltf|image|compare) targets+=("$1"); shift ;;
    *) echo "fuzz.sh: unknown argument '$1' (targets: ${all_targets[*]})" >&2; exit 2 ;;
  esac
done
((${#targets[@]})) || targets=("${all_targets[@]}")
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "fuzz.sh: --time takes whole seconds" >&2; exit 2; }

# clang and libFuzzer are only needed here, so CI (tools/debian-packages.txt) does not install them.
if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  sudo=""
  [[ $(id -u) -eq 0 ]] || sudo="sudo"
  $sudo apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev >&2
fi

build=build-fuzz
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
if [[ ! -f $build/CMakeCache.txt ]]; then
  cmake -S . -B $build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
        -DPBRENDER_FUZZ=ON -DPBRENDER_WERROR=OFF "${launcher[@]}" >/dev/null
fi
cmake --build $build -j "${FUZZ_JOBS:-2}" --target "${targets[@]/#/fuzz_}"
((build_only)) && exit 0

out="${FUZZ_OUT:-$root/$build/fuzz-out}"
seeds="$root/$build/fuzz-seeds"
asset_root="${PBRENDER_ASSET_ROOT:-$root/../shared/assets}"
mkdir -p "$out"
if [[ -d "$asset_root/models" ]]; then
  rm -rf "$seeds" && python3 tools/fuzz_seeds.py shared "$asset_root" "$seeds"
else
  echo "fuzz.sh: no shared assets at $asset_root; seeding from the repository only"
fi
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tests/fuzz/lsan.supp:print_suppressions=0}"

summary=()
status=0
for t in "${targets[@]}"; do
  corpus="$root/$build/fuzz-corpus/$t"  # grows from run to run; the seeds are only read
  artifacts="$out/$t"
  mkdir -p "$corpus" "$artifacts"
  inputs=("$corpus" "tests/fuzz/corpus/$t")
  [[ $t == scene ]] && inputs+=(scenes)
  [[ -d "$seeds/$t" ]] && inputs+=("$seeds/$t")
  dict=()
  [[ -f tests/fuzz/$t.dict ]] && dict=(-dict="tests/fuzz/$t.dict")
  log="$artifacts/fuzz.log"
  echo "== fuzz_$t for ${seconds}s (log: $log)"
  start=$(date +%s)
  rc=0
  "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -rss_limit_mb="${FUZZ_RSS_MB:-2048}" \
      -timeout="${FUZZ_TIMEOUT:-10}" -max_len="${FUZZ_MAX_LEN:-65536}" -artifact_prefix="$artifacts/" -print_final_stats=1 \
      "${dict[@]}" ${FUZZ_ARGS:-} "${inputs[@]}" >"$log" 2>&1 || rc=$?
  elapsed=$(($(date +%s) - start))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  findings=$(find "$artifacts" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'slow-unit-*' \) | wc -l)
  ((rc == 0)) || status=1
  summary+=("$(printf '%-8s %5ss  %8s execs  %6s exec/s  corpus %5s  findings %s%s' "$t" "$elapsed" \
    "${execs:-?}" "${rate:-?}" "$(find "$corpus" -type f | wc -l)" "$findings" \
    "$( ((rc == 0)) || echo "  (exit $rc: see $log)")")")
  ((rc == 0)) || tail -40 "$log" | grep -E 'ERROR|SUMMARY|not an InputError|Test unit written' || true
done
echo "== summary (findings in $out)"
printf '%s\n' "${summary[@]}"
exit $status
