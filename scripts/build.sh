#!/usr/bin/env bash
# Builds the package in a catkin workspace under build/.ws (the package is
# linked into its src/), so the source tree stays clean. The workspace's
# name starts with a dot because roslaunch searches a package's folder
# following symlinks and skips only dot-folders: anything else would lead it
# round the link back into the workspace forever.
set -eo pipefail
export PATH=/usr/bin:$PATH
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ws="$root/build/.ws"
mkdir -p "$ws/src"
# catkin writes the test environment (build/catkin_generated/setup_cached.sh,
# which ctest runs every test under) at the first configure, with only the
# folders that exist then: without this one the rospy nodes of the tests
# would not find the package's generated Python messages.
mkdir -p "$ws/devel/lib/python3/dist-packages"
touch "$root/build/CATKIN_IGNORE"
ln -sfn "$root" "$ws/src/ppo_tracking"
catkin_make -C "$ws" -DCMAKE_BUILD_TYPE=Release "$@"
