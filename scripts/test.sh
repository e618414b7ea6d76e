#!/usr/bin/env bash
# Installs what is missing, builds everything (release preset) and runs the whole test suite, then the hardening
# checks of scripts/check.sh (sanitizers, clang-tidy, cppcheck, a fuzz smoke run). Arguments go to the release
# ctest; FLEXARM_CHECKS=0 skips the hardening checks.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/cpu_time.sh
bash scripts/install-deps.sh
cpu_now
start=$SECONDS cpu_start=$CPU_NOW
cmake --preset release >/dev/null
cmake --build --preset release -j 2
cpu_now
echo "== release build: $((SECONDS - start)) s, CPU $((CPU_NOW - cpu_start)) s" >&2
test_start=$SECONDS cpu_test_start=$CPU_NOW
ctest --preset release "$@"
cpu_now
echo "== release test suite: $((SECONDS - test_start)) s, CPU $((CPU_NOW - cpu_test_start)) s" >&2
echo "== release build and test suite: $((SECONDS - start)) s, CPU $((CPU_NOW - cpu_start)) s" >&2
[ "${FLEXARM_CHECKS:-1}" = 0 ] || bash scripts/check.sh
