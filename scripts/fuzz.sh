#!/usr/bin/env bash
# Builds the libFuzzer target of the config loader (clang, ASan + UBSan) in build-fuzz/ and
# runs it for a bounded time: scripts/fuzz.sh [seconds] (default 60). Seeds: fuzz/corpus/;
# inputs it finds are kept in build-fuzz/corpus/, a crashing one in build-fuzz/artifacts/.
# Fails on any crash, sanitizer report, leak, uncaught exception, hang (> 10 s) or > 2 GB RSS.
# The library is built as released (-O2 -g -DNDEBUG); FUZZ_ASSERTIONS=1 keeps the assertions
# (Eigen's too) in, which finds more: see fuzz/README.md.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
bash scripts/install-deps.sh
build=build-fuzz
flags="-O2 -g -DNDEBUG"
if [[ "${FUZZ_ASSERTIONS:-0}" == 1 ]]; then flags="-O2 -g"; build=build-fuzz-assert; fi
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DHDMM_FUZZ=ON -DHDMM_BUILD_TESTS=OFF \
  -DHDMM_BUILD_BENCH=OFF -DHDMM_BUILD_APP=OFF -DHDMM_BUILD_PYTHON=OFF -DHDMM_UNITY=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" >/dev/null
cmake --build "$build" -j"$(nproc)" --target fuzz_config
mkdir -p "$build/corpus" "$build/artifacts" "$build/tmp"
log="$build/fuzz_config.log"
status=0
HDMM_FUZZ_TMPDIR="$PWD/$build/tmp" "$build/fuzz/fuzz_config" "$build/corpus" fuzz/corpus \
  -dict=fuzz/yaml.dict -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$build/artifacts/" -print_final_stats=1 >"$log" 2>&1 || status=$?
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n1)
rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n1)
if ((status != 0)); then
  tail -n 80 "$log" >&2
  echo "fuzz_config: FAILED (exit $status) after ${runs:-?} executions; the input is in $build/artifacts/" >&2
  exit 1
fi
echo "fuzz_config: ${runs:-?} executions in ${seconds} s (${rate:-?}/s), corpus $(ls "$build/corpus" | wc -l) inputs, no crash"
