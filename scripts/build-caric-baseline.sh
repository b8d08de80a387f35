#!/usr/bin/env bash
# Builds the unmodified CARIC reference baseline (a ROS 1 test client for the bridge of issue 16) in a
# catkin workspace of its own, together with swarm-inspect's three stand-in packages (ros/shims/) for
# what Debian 12 lacks: caric_mission (the ppcom service type), mav_msgs (empty) and octomap_msgs.
#
#   scripts/build-caric-baseline.sh [WORKSPACE_DIR]
#
# WORKSPACE_DIR defaults to a new temporary folder under /tmp (printed). The baseline is copied from
# $CARIC_BASELINE_DIR, else from ../shared/third_party/caric_baseline beside the repository, else beside
# the repository it was cloned from (a clean clone elsewhere, as CI makes, finds it there); its files
# are never changed (GPL-2, a test client only: none of it goes into this project).
# Needs the packages of scripts/install-ros-deps.sh. Recipe: docs/caric-rules.md §15.4.
set -euo pipefail

repo_root=$(cd "$(dirname "$0")/.." && pwd)
baseline_dir=${CARIC_BASELINE_DIR:-$(bash "$repo_root/scripts/find-caric-baseline.sh")}
shims_dir=$repo_root/ros/shims
shims=(caric_mission mav_msgs octomap_msgs)

# Only the system's programs: a python3 found earlier on PATH (pyenv's, for one) lacks catkin_pkg,
# which catkin_make and the message generators import.
system_path=/usr/sbin:/usr/bin:/sbin:/bin

# Stop early, with one line, when ROS or the baseline is not there (exit 2: nothing was built).
ros_installed() {
  PATH=$system_path command -v catkin_make >/dev/null 2>&1 || return 1
  [ -f /usr/share/catkin/cmake/catkinConfig.cmake ] || return 1
  # roscpp's CMake config lives under the multiarch library folder (/usr/lib/x86_64-linux-gnu/...).
  compgen -G "/usr/lib/*/cmake/roscpp/roscppConfig.cmake" >/dev/null
}
if ! ros_installed; then
  echo "build-caric-baseline: ROS 1 (catkin, roscpp) is not installed; run scripts/install-ros-deps.sh first" >&2
  exit 2
fi
if [ ! -f "$baseline_dir/package.xml" ] || [ ! -f "$baseline_dir/CMakeLists.txt" ]; then
  echo "build-caric-baseline: no CARIC baseline at $baseline_dir (set CARIC_BASELINE_DIR to its folder)" >&2
  exit 2
fi
baseline_dir=$(cd "$baseline_dir" && pwd)

# The workspace: the one given (created if need be) or a fresh temporary one.
if [ $# -ge 1 ]; then
  workspace=$1
  mkdir -p "$workspace"
else
  workspace=$(mktemp -d /tmp/caric-baseline-ws.XXXXXX)
fi
workspace=$(cd "$workspace" && pwd)
echo "build-caric-baseline: workspace $workspace"

# src/ gets fresh copies of the shims and of the baseline on every run, so a reused workspace never
# builds stale sources; only these four folders of src/ are replaced, nothing else in it is touched.
mkdir -p "$workspace/src"
for pkg in "${shims[@]}" caric_baseline; do
  rm -rf "${workspace:?}/src/$pkg"
done
for pkg in "${shims[@]}"; do
  cp -a "$shims_dir/$pkg" "$workspace/src/$pkg"
done
mkdir "$workspace/src/caric_baseline"
cp -a "$baseline_dir/." "$workspace/src/caric_baseline/"
rm -rf "$workspace/src/caric_baseline/.git"  # a checkout's history is not needed to build

# PCL 1.13 no longer includes these Boost headers, which the baseline relies on getting through it;
# the define keeps boost/bind.hpp's placeholders (_1, _2) global as the baseline expects.
cxx_flags="-DBOOST_BIND_GLOBAL_PLACEHOLDERS -include boost/bind.hpp -include boost/algorithm/string.hpp"
jobs=$(nproc)

# catkin_make with the system PATH and without any ROS workspace from the caller's environment, so the
# build sees Debian's ROS in /usr and this workspace only.
run_catkin_make() {
  (cd "$workspace" &&
    env -u CMAKE_PREFIX_PATH -u ROS_PACKAGE_PATH -u PYTHONPATH -u PYTHONHOME PATH=$system_path \
      catkin_make -j"$jobs" -DCATKIN_WHITELIST_PACKAGES="$1" \
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="$cxx_flags")
}

# Two passes: the baseline's targets do not depend on caric_mission's generated header, so the shims
# (and their generated messages) are built completely first, then the baseline on its own.
start=$(date +%s)
echo "build-caric-baseline: pass 1 of 2: ${shims[*]}"
run_catkin_make "$(IFS=';'; echo "${shims[*]}")"
if [ ! -f "$workspace/devel/include/octomap_msgs/conversions.h" ]; then
  echo "build-caric-baseline: octomap_msgs/conversions.h did not reach $workspace/devel/include" >&2
  exit 1
fi
echo "build-caric-baseline: pass 2 of 2: caric_baseline"
run_catkin_make caric_baseline

# The two executables of the baseline's CMakeLists.txt: gcs_task (one, global) and baseline_planner
# (one per vehicle).
bin_dir=$workspace/devel/lib/caric_baseline
for exe in gcs_task baseline_planner; do
  if [ ! -x "$bin_dir/$exe" ]; then
    echo "build-caric-baseline: the build ended without $bin_dir/$exe" >&2
    exit 1
  fi
done
echo "build-caric-baseline: built in $(($(date +%s) - start)) s"
echo "build-caric-baseline: gcs_task         $bin_dir/gcs_task"
echo "build-caric-baseline: baseline_planner $bin_dir/baseline_planner"
echo "build-caric-baseline: to run them: source $workspace/devel/setup.bash (roscore must be running)"
