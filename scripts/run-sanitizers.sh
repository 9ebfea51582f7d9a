#!/usr/bin/env bash
# The sanitizer stage of CI (docs/hardening.md): builds every test with AddressSanitizer and
# UndefinedBehaviorSanitizer (the `asan` preset, build/asan; without the ParaView plugin, whose
# pvbatch cannot load an ASan library) and runs them all, LeakSanitizer on: a leak in our code,
# an out-of-bounds access or undefined behaviour fails the test that caused it. Benchmarks'
# smoke runs are left out (they time, and run the same code as the tests). Extra arguments go
# to ctest, e.g. scripts/run-sanitizers.sh -R Hanning
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh
echo "+ cmake --preset asan"
cmake --preset asan >build-asan-configure.log 2>&1 || { cat build-asan-configure.log; exit 1; }
rm -f build-asan-configure.log
echo "+ cmake --build --preset asan"
cmake --build --preset asan -j "$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$PWD/Testing/Hardening/lsan.supp:print_suppressions=0:${LSAN_OPTIONS:-}"
echo "+ ctest --preset asan -j $(nproc) -LE benchmark $*"
ctest --preset asan -j "$(nproc)" -LE benchmark "$@"
