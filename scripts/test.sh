#!/usr/bin/env bash
# Command two of the README: installs, builds and runs every test (gtest and
# rostest in the catkin build, then the core's unit tests again under
# AddressSanitizer and UndefinedBehaviorSanitizer). Exits non-zero when any
# test fails.
set -eo pipefail
export PATH=/usr/bin:$PATH
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc)

"$root/scripts/install_dependencies.sh"
"$root/scripts/build.sh" -j"$jobs"

echo "== catkin tests (gtest + rostest)"
"$root/scripts/build.sh" -j"$jobs" tests
status=0
# The devel space's setup puts its own core library on LD_LIBRARY_PATH, which
# would win over the sanitizer build's: it is sourced in this subshell only.
(source "$root/build/.ws/devel/setup.bash" && cd "$root/build/.ws/build" && ctest --output-on-failure -j1) ||
  status=1

echo "== core unit tests under AddressSanitizer + UndefinedBehaviorSanitizer"
cmake -S "$root" -B "$root/build/sanitize" -DPPO_TRACKING_CORE_ONLY=ON \
  -DPPO_TRACKING_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$root/build/sanitize" -j"$jobs" --target ppo_tracking_unit_tests ppo_epoch_dump
# The learning smoke test trains full-size networks: minutes natively, far
# longer under the sanitizers; it runs in the catkin build above.
(cd "$root/build/sanitize" && env -u LD_LIBRARY_PATH ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j"$jobs" -E LearningSmoke) || status=1

if [ "$status" -ne 0 ]; then
  echo "test.sh: FAILED" >&2
else
  echo "test.sh: all tests passed"
fi
exit "$status"
