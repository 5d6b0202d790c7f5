#!/bin/sh
# Builds walk with clang, AddressSanitizer and UndefinedBehaviorSanitizer in its own build
# folder and runs each libFuzzer target for a bounded time. By hand or on a schedule, not in CI
# (CI replays tests/fuzz/regressions/ with the test fuzz_test_regressions).
#
#   tests/fuzz/run_fuzzers.sh [SECONDS] [TARGET...]   fuzz each target SECONDS (default 120)
#   tests/fuzz/run_fuzzers.sh --tests                 the sanitizer build's config, regression
#                                                     and loader tests instead
# Targets: urdf footstep_plan scenario mpc_problem (tests/fuzz/fuzz_targets.hpp).
# Environment: WALK_FUZZ_BUILD (build folder, default build-fuzz), WALK_FUZZ_JOBS (parallel
# compile jobs, default 2), WALK_FUZZ_ARGS (more libFuzzer flags).
# Needs Debian's clang and libclang-rt-14-dev (the fuzzer and sanitizer runtimes), and llvm-14
# for llvm-symbolizer (reports with file and line); ccache is used if installed.
#
# The seed corpus is made from the repository's files: the shipped robots, plans and scenarios
# and the regression inputs. New inputs are kept in <build>/corpus/<target>/; crashes, leaks,
# timeouts and out-of-memory inputs in <build>/artifacts/<target>/. A finding, once fixed, goes
# to tests/fuzz/regressions/<target>/ (name it *.error.* if it must be rejected).
set -eu

src=$(cd "$(dirname "$0")/../.." && pwd)
build=${WALK_FUZZ_BUILD:-$src/build-fuzz}
jobs=${WALK_FUZZ_JOBS:-2}
all_targets="urdf footstep_plan scenario mpc_problem"

sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
flags="$sanitize -fsanitize=fuzzer-no-link -g -O1"
launcher=""
if command -v ccache >/dev/null 2>&1; then
  launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache"
fi

configure() {
  # A build type of our own with no flags of its own: the flags above are the whole
  # optimisation and asserts stay on (an empty CMAKE_BUILD_TYPE is made Release by the top
  # CMakeLists.txt, which would add -O3 -DNDEBUG).
  cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Fuzz -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="$sanitize" -DCMAKE_SHARED_LINKER_FLAGS="$sanitize" \
    -DWALK_BUILD_FUZZERS=ON $launcher >/dev/null
}

# A leak is a finding too; the sanitizer stops at the first error of any kind.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

if [ "${1:-}" = "--tests" ]; then
  configure
  tests="core_test_config_node core_test_config_overrides core_test_config_writer
         core_test_config_limits core_test_config_yaml_text core_test_urdf_errors
         planners_test_footstep_plan sim_test_scenario fuzz_test_regressions"
  # shellcheck disable=SC2086
  cmake --build "$build" -j "$jobs" --target $tests
  status=0
  for t in $tests; do
    dir=$(dirname "$(find "$build" -name "$t" -type f -perm -u+x | head -n 1)")
    echo "== $t"
    "$dir/$t" --gtest_brief=1 || status=1
  done
  exit $status
fi

seconds=${1:-120}
[ $# -gt 0 ] && shift
targets=${*:-$all_targets}

configure
fuzzers=""
for t in $targets; do fuzzers="$fuzzers fuzz_$t"; done
# shellcheck disable=SC2086
cmake --build "$build" -j "$jobs" --target $fuzzers

# Tokens that mutations rarely invent: YAML aliases and merge keys, huge and special numbers,
# nesting, URDF elements.
dict="$build/walk.dict"
cat >"$dict" <<'EOF'
"&a"
"*a"
"<<: *a"
"1e308"
"-1e308"
"1.8e308"
"1e309"
"5e-324"
".nan"
".inf"
"-.inf"
"0x7fffffff"
"[[[["
"{{{{"
"!!str"
"<link name=\"l\">"
"<joint name=\"j\" type=\"revolute\">"
"<mass value=\"1e308\"/>"
"<limit effort=\"1e300\" lower=\"-1\" upper=\"1\" velocity=\"1\"/>"
"<origin xyz=\"0 0 1e308\" rpy=\"0 0 0\"/>"
"<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
EOF

status=0
for t in $targets; do
  corpus="$build/corpus/$t"
  artifacts="$build/artifacts/$t"
  mkdir -p "$corpus" "$artifacts"
  case $t in
    urdf) seeds="$src/models/robots/*.urdf" ;;
    footstep_plan) seeds="$src/planners/plans/*.yaml" ;;
    scenario) seeds="$src/sim/scenarios/*.yaml" ;;
    *) seeds="" ;;
  esac
  # shellcheck disable=SC2086
  for f in $seeds "$src/tests/fuzz/regressions/$t"/*; do
    [ -f "$f" ] && cp "$f" "$corpus/seed-$(basename "$f")"
  done
  stamp="$build/fuzz_$t.started"
  touch "$stamp"
  exe=$(find "$build" -name "fuzz_$t" -type f -perm -u+x | head -n 1)
  echo "== fuzz_$t for $seconds s (corpus $corpus)"
  # One worker process at a time (-fork=1; the machine is shared) that is restarted after a
  # crash, a timeout or running out of memory, so that one finding does not end the run;
  # 64 kB inputs, 10 s per input, 2 GB of memory.
  # shellcheck disable=SC2086
  "$exe" "$corpus" -dict="$dict" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
    -rss_limit_mb=2048 -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    -artifact_prefix="$artifacts/" ${WALK_FUZZ_ARGS:-} >"$build/fuzz_$t.log" 2>&1 || status=1
  grep -v NEW_FUNC "$build/fuzz_$t.log" | tail -n 3
  # Only this run's findings (the folder keeps those of earlier runs).
  found=$(find "$artifacts" -type f -newer "$stamp" | wc -l)
  echo "== fuzz_$t: $found new finding(s) in $artifacts"
  find "$artifacts" -type f -newer "$stamp" | sed 's/^/   /'
  [ "$found" -eq 0 ] || status=1
done
exit $status
