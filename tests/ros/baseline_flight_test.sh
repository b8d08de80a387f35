#!/usr/bin/env bash
# make ros-test: the unmodified CARIC reference baseline flies in `swarm-inspect ros`. Builds it
# (scripts/build-caric-baseline.sh), starts roscore on a free port, the bridge on towers 2E3P for
# ROS_TEST_MISSION_S (240) s of mission at ROS_TEST_RATE (2) x real time (this 2-core machine keeps up:
# docs/ros.md), gcs_task and five baseline_planners (scripts/run-caric-node.sh); then checks what the
# bridge printed and wrote: every node registered with ppcom, each vehicle got the GCS's task message,
# the explorers sent their maps, no node of the GCS's teams died, the vehicles the GCS gave a team took
# off, the score is > 0 and rising, every collision happened while its vehicle flew a setpoint its
# own node sent in the last 0.5 s (the baseline's photographers fly into tower faces nobody scanned: reported, not
# failed on), and each commanded vehicle went without a fresh setpoint for less than
# ROS_TEST_MAX_GAP_SHARE (25) % of its ticks. Everything started is stopped by PID at the end, pass or
# fail (tests/ros/baseline_lib.sh: the part ros-fidelity shares).
set -euo pipefail
mission_s=${ROS_TEST_MISSION_S:-240}
rate=${ROS_TEST_RATE:-2}
max_gap_share=${ROS_TEST_MAX_GAP_SHARE:-25}
# shellcheck source-path=SCRIPTDIR source=baseline_lib.sh
source "$(dirname "$0")/baseline_lib.sh"

# One flight in its own folder DIR (a roscore of its own), then the checks. Exit status: 0 all checks
# pass; 3 the only failure is that nodes of the GCS's teams segfaulted (exit 139); 1 anything else.
fly_and_check() {
  local dir=$1
  mkdir -p "$dir"
  bl_start_roscore "$dir"
  bl_fly "$dir" --scenario towers --fleet 2E3P --time-limit "$mission_s" --rate "$rate" \
    --startup-wait 10
  check_flight "$dir"
}

check_flight() {
/usr/bin/python3 - "$1" "$max_gap_share" "$died_status" "${vehicles[@]}" <<'PY'
import csv, json, re, sys
work, max_gap, vehicles = sys.argv[1], float(sys.argv[2]), sys.argv[4:]
died_status = dict(d.rsplit(":", 1) for d in sys.argv[3].split())
died = sorted(died_status)
log = open(f"{work}/bridge.log").read()
result = json.load(open(f"{work}/out/result.json"))
failures = []  # (what, the vehicle it is about, or None)
def check(ok, what, about=None):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok: failures.append((what, about))
registered = set(re.findall(r"registered: (\S+) ->", log))
check(registered == set(vehicles) | {"gcs"}, f"every node registered with ppcom ({sorted(registered)})")
for v in vehicles:
    m = re.search(rf"to /task_assign/{v}: (\d+)", log)
    check(m is not None and int(m.group(1)) > 0, f"{v} got the GCS's task message")
for e in ("jurong", "raffles"):
    m = re.search(rf"from {e} /broadcast: (\d+)", log)
    check(m is not None and int(m.group(1)) > 0, f"explorer {e} sent its map and state on /broadcast")
teamed = [v for v in vehicles if re.search(rf"^/{v}$", open(f"{work}/gcs_task.log").read(), re.M)]
flown = {r["name"]: r["distance_m"] for r in result["vehicles"]}
teamed_died = (set(teamed) | {"gcs"}) & set(died)
check(not teamed_died, f"no node of the GCS's teams died (died: {died or 'none'})", "died")
for v in teamed:
    check(flown.get(v, 0.0) > 1.0, f"{v}, in a team of the GCS, took off ({flown.get(v, 0.0):.0f} m flown)", v)
check(len(teamed) >= 4, f"the GCS put {len(teamed)} of 5 vehicles in teams ({teamed})")
rows = list(csv.reader(open(f"{work}/out/timeline.csv")))[1:]
scores = [float(r[1]) for r in rows]
check(result["score"] > 0 and len(scores) > 2 and scores[-1] > scores[len(scores) // 2] > 0,
      f"the score is > 0 and rising ({scores[len(scores) // 2] if scores else 0:.1f} at half time, {result['score']:.1f} at the end)")
# A collision is the node's own when its vehicle was flying a setpoint its node sent in the last 0.5 s:
# the node was alive and commanding, the bridge did not leave it without commands. (The simulator holds
# a vehicle after 0.1 s without one; the baseline sends at 10 Hz, so a collision may fall in such a
# hold of a few ticks, still carried by where its node was sending it.)
# The unmodified baseline treats space its explorers never scanned as free, and on towers its
# photographers fly into tower faces there (docs/ros.md); those collisions are reported, not failed on.
for c in result["collisions"]:
    m = re.search(rf"^  {c['vehicle']} lost at [\d.]+ s, ([\d.]+) s after its node's last setpoint \((.*)\)$", log, re.M)
    age = float(m.group(1)) if m else None
    print(f"note  collision at {c['time_s']:.1f} s: {c['vehicle']} hit {c['other']} at {c['position_m']}, "
          f"flying its node's setpoint '{m.group(2) if m else '?'}'")
    check(age is not None and age <= 0.5,
          f"{c['vehicle']} was flying its node's setpoint when it collided ({age} s old; <= 0.5 s)")
print(f"note  {len(result['collisions'])} collision(s) in all")
for m in re.finditer(r"^  (\w+)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+) \(([\d.]+)%\)$", log, re.M):
    name, trajectories, share = m.group(1), int(m.group(2)), float(m.group(8))
    if trajectories > 0:
        check(share < max_gap, f"{name} went without a fresh setpoint for {share}% of its ticks (< {max_gap}%)", name)
# The baseline's planner sometimes segfaults on its own (seen once in CI at 41d8c32: raffles, in a team,
# right after its fly-in search printed "Not find point in layer"; docs/ros.md). Only that case may be
# flown again, when every failure is that death or about a dead node (its take-off, its setpoints); a
# bridge that makes nodes crash does so in both flights.
segv_only = (teamed_died and all(died_status[n] == "139" for n in teamed_died)
             and all(about == "died" or about in teamed_died for _, about in failures))
sys.exit(0 if not failures else 3 if segv_only else 1)
PY
}

bl_init ros-test
bl_build_baseline
status=0
fly_and_check "$work/flight1" || status=$?
if [ "$status" -eq 3 ]; then
  echo "note  a node of the GCS's teams segfaulted in the baseline's own code: the flight once more"
  bl_stop
  status=0
  fly_and_check "$work/flight2" || status=$?
fi
[ "$status" -eq 0 ] || { echo "ros-test: FAILED (logs in $work)" >&2; exit 1; }
