# shellcheck shell=bash
# Sourced by tests/ros/baseline_flight_test.sh (make ros-test) and tests/ros/fidelity_test.sh
# (make ros-fidelity): what both need to fly the unmodified CARIC reference baseline in
# `swarm-inspect ros`: build it (scripts/build-caric-baseline.sh), start roscore on a free port, start
# the bridge and the nodes (gcs_task, a baseline_planner per vehicle, scripts/run-caric-node.sh), wait
# for the bridge, note the nodes that died, and stop everything started, by PID, on exit (pass or fail).
#
#   bl_init NAME               messages start with "NAME:", logs in a new /tmp/si-NAME.XXXXXX ($work)
#   bl_build_baseline          into build/caric-baseline-ws; sets $bin (its executables' folder)
#   bl_start_roscore DIR       a master on the first free port of 11400..11599; its log in DIR
#   bl_fly DIR ROS_ARGS...     `swarm-inspect ros ROS_ARGS... --out DIR/out --quiet` (log DIR/bridge.log)
#                              with the nodes (logs DIR/<node>.log); prints the bridge's log; sets $died
#                              (the nodes that died, by name) and $died_status ("name:status" each)
#   bl_stop                    stops everything started so far (the EXIT trap calls it too)
# The caller sets -euo pipefail.

bl_repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cli=$bl_repo/build/bin/swarm-inspect
vehicles=(jurong raffles sentosa changi nanyang)
system_path=/usr/sbin:/usr/bin:/sbin:/bin
pids=()
died=
died_status=
declare -A node_pid

bl_init() {
  bl_name=$1
  [ -x "$cli" ] || { echo "$bl_name: $cli is missing; run make ros" >&2; exit 2; }
  work=$(mktemp -d "/tmp/si-$bl_name.XXXXXX")
  echo "$bl_name: logs in $work"
  trap bl_stop EXIT
}

bl_stop() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  sleep 1
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  pids=()
}

bl_build_baseline() {
  local ws=$bl_repo/build/caric-baseline-ws
  bash "$bl_repo/scripts/build-caric-baseline.sh" "$ws" > "$work/baseline-build.log" 2>&1 ||
    { echo "$bl_name: the baseline did not build (log: $work/baseline-build.log)" >&2; exit 1; }
  bin=$ws/devel/lib/caric_baseline
}

bl_start_roscore() {
  local dir=$1 port='' p
  # A free port for the master: the first in 11400..11599 nobody listens on.
  for p in $(seq 11400 11599); do
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then port=$p; break; fi
  done
  [ -n "$port" ] || { echo "$bl_name: no free port in 11400..11599" >&2; exit 1; }
  export ROS_MASTER_URI=http://127.0.0.1:$port ROS_HOME=$work/home ROS_LOG_DIR=$work/log
  PATH=$system_path roscore -p "$port" > "$dir/roscore.log" 2>&1 &
  pids+=($!)
  for _ in $(seq 1 100); do
    if PATH=$system_path rosparam get /run_id > /dev/null 2>&1; then break; fi
    sleep 0.2
  done
  PATH=$system_path rosparam get /run_id > /dev/null 2>&1 || { echo "$bl_name: roscore did not start" >&2; exit 1; }
}

bl_fly() {
  local dir=$1 bridge n v status log
  shift
  "$cli" ros "$@" --out "$dir/out" --quiet > "$dir/bridge.log" 2>&1 &
  bridge=$!
  pids+=("$bridge")
  sleep 1
  node_pid=()
  "$bl_repo/scripts/run-caric-node.sh" gcs "$bin/gcs_task" > "$dir/gcs_task.log" 2>&1 &
  pids+=($!)
  node_pid[gcs]=$!
  for v in "${vehicles[@]}"; do
    "$bl_repo/scripts/run-caric-node.sh" "$v" "$bin/baseline_planner" > "$dir/$v.log" 2>&1 &
    pids+=($!)
    node_pid[$v]=$!
  done
  if ! wait "$bridge"; then
    echo "$bl_name: the bridge failed:" >&2
    cat "$dir/bridge.log" >&2
    exit 1
  fi
  cat "$dir/bridge.log"
  # A node that died before the end: its vehicle held from then on (the mission went on without it).
  died=
  died_status=
  for n in gcs "${vehicles[@]}"; do
    if ! kill -0 "${node_pid[$n]}" 2>/dev/null; then
      status=0
      wait "${node_pid[$n]}" 2>/dev/null || status=$?
      log=$dir/$n.log
      [ "$n" = gcs ] && log=$dir/gcs_task.log
      echo "note  the node of $n exited with status $status before the end of the mission (log: $log)"
      died+="$n "
      died_status+="$n:$status "
    fi
  done
}
