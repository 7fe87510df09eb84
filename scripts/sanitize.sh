#!/usr/bin/env bash
# Builds hdmm and its whole test suite with AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer (gcc, -O1 -g1, assertions on) in build-sanitize/, without the
# benchmarks, and runs every test there. Any sanitizer report fails the run, also one from an
# `hdmm` process a test started: reports go to build-sanitize/sanitizer-reports/ too.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build=build-sanitize
# -O1 -g1 (line tables) without -DNDEBUG: quicker to build on 2 cores; Eigen's and the
# code's assertions are checked as well.
# No Python package: a sanitized extension module cannot be loaded by an uninstrumented python.
cmake -S . -B "$build" -DHDMM_SANITIZE=ON -DHDMM_BUILD_BENCH=OFF -DHDMM_BUILD_PYTHON=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" >/dev/null
cmake --build "$build" -j"$(nproc)"
reports="$PWD/$build/sanitizer-reports"
rm -rf "$reports" && mkdir -p "$reports"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:check_initialization_order=1:strict_init_order=1:exitcode=86:log_path=$reports/asan"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=86:log_path=$reports/ubsan"
export LSAN_OPTIONS="exitcode=86"
status=0
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 600 || status=$?
if compgen -G "$reports/*" >/dev/null; then
  echo "sanitizer reports:" >&2
  for f in "$reports"/*; do
    echo "== $f" >&2
    cat "$f" >&2
  done
  status=1
fi
exit "$status"
