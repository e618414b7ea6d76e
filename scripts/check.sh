#!/usr/bin/env bash
# The hardening checks, after the release build and its tests (scripts/test.sh runs this; CI runs test.sh):
#   1. the test suite again under AddressSanitizer + UndefinedBehaviorSanitizer (clang, the `asan` preset,
#      -Werror), leaving out test_planner_multiprecision (the slowest to compile) and the cases labelled slow (the
#      release run has both);
#   2. clang-tidy (.clang-tidy) on the project's own .cpp files in src/ and fuzz/;
#   3. cppcheck (warning, performance, portability) on src/, tests/, bench/, fuzz/, python/src/, embedded/ and docs/;
#   4. each libFuzzer target (built by the `asan` preset beside the tests), two at a time, for FLEXARM_FUZZ_SECONDS
#      (default 20) on its corpus in fuzz/corpus/.
# Each step prints its wall time and CPU time; any finding fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FLEXARM_FUZZ_SECONDS:-20}
source scripts/cpu_time.sh

step() {  # step NAME COMMAND...: runs it, prints the wall and CPU time it took
  local name=$1 start=$SECONDS cpu_start
  cpu_now
  cpu_start=$CPU_NOW
  shift
  echo "== check: $name" >&2
  "$@"
  cpu_now
  echo "== check: $name: $((SECONDS - start)) s, CPU $((CPU_NOW - cpu_start)) s" >&2
}

sanitizers() {
  cmake --preset asan >/dev/null
  cmake --build --preset asan
  # The cases labelled slow (LP searches, whole CLI error tables, CVODE sweeps: seconds in release, ten times that
  # instrumented) run in the release build only; the fuzz targets cover the tool's error paths under the sanitizers.
  ASAN_OPTIONS=detect_leaks=1 ctest --preset asan --label-exclude slow
}

tidy() {
  # Compile commands: the asan build's (clang), for src/ and fuzz/ alike.
  { printf '%s\n' src/*/*.cpp fuzz/*.cpp | xargs -P 2 -n 4 clang-tidy -p build/asan --quiet 2>&1; } |
    { grep -v -e '^[0-9]* warnings\? generated\.$' -e '^Suppressed [0-9]* warnings' \
             -e '^Use -header-filter=' -e '^$' || true; } > build/asan/clang-tidy.log
  if [ -s build/asan/clang-tidy.log ]; then cat build/asan/clang-tidy.log >&2; return 1; fi
}

static_analysis() {  # all of the project's own code
  cppcheck --enable=warning,performance,portability --std=c++17 --inline-suppr --error-exitcode=1 --quiet -j 2 \
    --suppress=missingIncludeSystem -I include -I src/cli -I tests/support \
    src tests bench fuzz python/src embedded docs/example_plan.cpp
}

fuzz_one() {  # fuzz_one TARGET: one libFuzzer target of the sanitizer build on its corpus
  local target=$1 work
  work=$(mktemp -d)  # new inputs go here, not into the repository's corpus
  # Absolute paths: fuzz_cli works in a scratch folder of its own.
  build/asan/fuzz/fuzz_$target -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 \
    -artifact_prefix="$PWD/build/asan/fuzz-$target-" -print_final_stats=1 "$work" "$PWD/fuzz/corpus/$target" \
    2> "build/asan/fuzz-$target.log" || { tail -n 60 "build/asan/fuzz-$target.log" >&2; rm -rf "$work"; return 1; }
  grep -h -e '^stat::number_of_executed_units' "build/asan/fuzz-$target.log" | sed "s/^/fuzz_$target: /" >&2
  rm -rf "$work"
}

fuzz() {  # the targets the sanitizer build made, two at a time: each libFuzzer process uses one core
  export -f fuzz_one
  export seconds
  printf '%s\n' parameters cli planner | xargs -P 2 -I '{}' bash -c 'fuzz_one "$1"' _ '{}'
}

step "ASan + UBSan build and test suite" sanitizers
step "clang-tidy" tidy
step "cppcheck" static_analysis
step "fuzz smoke run (${seconds} s per target)" fuzz
