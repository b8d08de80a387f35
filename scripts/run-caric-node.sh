#!/usr/bin/env bash
# Starts one CARIC participant node for `swarm-inspect ros` without roslaunch, with the namespace and
# remaps of CARIC's launch files (the reference baseline's launch/run.launch): a vehicle node runs in
# namespace <vehicle> and its /cloud_inW, /nbr_odom_cloud, /ground_truth/odometry, /firefly/gimbal and
# /firefly/command/* topics are remapped to /<vehicle>/...; a GCS node runs in the root namespace.
#
#   scripts/run-caric-node.sh gcs EXECUTABLE [ARGS...]        e.g. the baseline's gcs_task
#   scripts/run-caric-node.sh VEHICLE EXECUTABLE [ARGS...]    e.g. jurong .../baseline_planner
#
# The node uses sim time (the bridge sets /use_sim_time) and ROS_MASTER_URI from the environment. It
# runs in the foreground (exec): start it with & and stop it by its PID (SIGTERM).
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: run-caric-node.sh gcs|VEHICLE EXECUTABLE [ARGS...]" >&2
  exit 2
fi
who=$1
exe=$2
shift 2
if [ ! -x "$exe" ]; then
  echo "run-caric-node: $exe is not an executable" >&2
  exit 2
fi
case "$who" in
  gcs)
    exec "$exe" "$@" __name:=gcs_task
    ;;
  *[!a-z0-9_]* | "")
    echo "run-caric-node: '$who' is not a vehicle name (lower-case letters, digits, _)" >&2
    exit 2
    ;;
  *)
    exec "$exe" "$@" __ns:="$who" __name:="$(basename "$exe")" \
      /cloud_inW:="/$who/cloud_inW" \
      /nbr_odom_cloud:="/$who/nbr_odom_cloud" \
      /ground_truth/odometry:="/$who/ground_truth/odometry" \
      /firefly/gimbal:="/$who/gimbal" \
      /firefly/command/gimbal:="/$who/command/gimbal" \
      /firefly/command/trajectory:="/$who/command/trajectory" \
      /firefly/map:="/$who/map" \
      /firefly/Nbr_mask:="/$who/Nbr_mask" \
      /firefly/path_show:="/$who/path_show"
    ;;
esac
