#!/usr/bin/env bash
# make ros-fidelity: the unmodified CARIC reference baseline flies in `swarm-inspect ros` on CARIC's
# public site mbs (a caric_mission checkout: $CARIC_DIR, else ../shared/caric_mission beside this
# repository or the one it was cloned from), 2E3P, for FIDELITY_MISSION_S (852.585, the mission time
# CARIC's published baseline score is for) s, and passes when the score is within +-15% of that score,
# 812.354 (docs/caric-rules.md §14): [690.5, 934.2].
# Rate: FIDELITY_RATE when set (that rate only); else 2x real time first and, when more than
# FIDELITY_MAX_LATE_SHARE (1) % of the ticks were stepped late (> 0.1 s of sim time behind the target,
# the bridge's own count), again at 1x, which then decides. Prints the score, the band, the rate, the
# late ticks, who was lost and when, and PASS (exit 0) or FAIL (exit 1); without the CARIC files or the
# baseline's sources, one line and exit 2. Not in CI: about 8 minutes at 2x, 16 at 1x.
#   tests/ros/fidelity_test.sh [--inputs-only]   (--inputs-only: check the inputs, run nothing)
# Shares the flying with make ros-test (tests/ros/baseline_lib.sh); everything started is stopped by PID
# at the end, pass or fail.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
mission_s=${FIDELITY_MISSION_S:-852.585}
max_late_share=${FIDELITY_MAX_LATE_SHARE:-1}
published=812.354

if [ -n "${CARIC_DIR:-}" ]; then
  caric_dir=$CARIC_DIR
else
  caric_dir=$repo/../shared/caric_mission
  origin=$(git -C "$repo" remote get-url origin 2>/dev/null || true)
  if [ ! -d "$caric_dir/launch" ] && [ -n "$origin" ] && [ -d "$origin/../shared/caric_mission/launch" ]; then
    caric_dir=$origin/../shared/caric_mission
  fi
fi
for f in launch/run_mbs.launch worlds/mbs.world models/mbs/mbs_interest_points.pcd; do
  if [ ! -f "$caric_dir/$f" ]; then
    echo "ros-fidelity: no CARIC mission files at $caric_dir ($f is missing; set CARIC_DIR to a caric_mission checkout)" >&2
    exit 2
  fi
done
caric_dir=$(cd "$caric_dir" && pwd)
baseline_dir=${CARIC_BASELINE_DIR:-$(bash "$repo/scripts/find-caric-baseline.sh")}
if [ ! -f "$baseline_dir/package.xml" ]; then
  echo "ros-fidelity: no CARIC baseline sources at $baseline_dir (set CARIC_BASELINE_DIR to their folder)" >&2
  exit 2
fi
[ "${1:-}" = --inputs-only ] && exit 0

# shellcheck source-path=SCRIPTDIR source=baseline_lib.sh
source "$(dirname "$0")/baseline_lib.sh"
bl_init ros-fidelity
bl_build_baseline

# One flight at rate $1 in $work/rate$1; then bl_stop, so a second flight starts from nothing.
fly_at() {
  local dir=$work/rate$1 start
  mkdir -p "$dir"
  start=$(date +%s)
  bl_start_roscore "$dir"
  bl_fly "$dir" --caric "$caric_dir" --scenario mbs --fleet 2E3P --time-limit "$mission_s" --rate "$1" \
    --startup-wait 10
  bl_stop
  echo "$(($(date +%s) - start))" > "$dir/wall_s"
}

# The late ticks' share of a flight, in percent (the bridge's line "bridge   ..., N of M ticks late").
late_share() {
  /usr/bin/python3 - "$work/rate$1/bridge.log" <<'PY'
import re, sys
m = re.search(r"^bridge .*?, (\d+) of (\d+) ticks late", open(sys.argv[1]).read(), re.M)
print(f"{100.0 * int(m.group(1)) / max(int(m.group(2)), 1):.3f}" if m else "100")
PY
}

if [ -n "${FIDELITY_RATE:-}" ]; then
  rate=$FIDELITY_RATE
  fly_at "$rate"
else
  rate=2
  fly_at 2
  share=$(late_share 2)
  if /usr/bin/python3 -c "import sys; sys.exit(0 if float('$share') > float('$max_late_share') else 1)"; then
    echo "ros-fidelity: at 2x, $share% of the ticks were late (> $max_late_share%): flying again at 1x"
    rate=1
    fly_at 1
  fi
fi

/usr/bin/python3 - "$work" "$rate" "$published" "$mission_s" "$died" <<'PY'
import json, re, sys
work, rate, published, mission_s, died = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4], sys.argv[5].split()
lines = []
for d in sorted(__import__("glob").glob(f"{work}/rate*"), reverse=True):  # in flight order: 2x, then 1x
    log = open(f"{d}/bridge.log").read()
    result = json.load(open(f"{d}/out/result.json"))
    m = re.search(r"^bridge +([\d.]+)x real time \(target ([^)]*)\), (\d+) of (\d+) ticks late", log, re.M)
    lost = re.findall(r"^  (\w+) lost at ([\d.]+) s", log, re.M)
    wall = open(f"{d}/wall_s").read().strip()
    r = d.rsplit("rate", 1)[1]
    lines.append(f"ros-fidelity: at {r}x: score {result['score']:.1f}, achieved {m.group(1)}x, "
                 f"{m.group(3)} of {m.group(4)} ticks late ({100.0 * int(m.group(3)) / int(m.group(4)):.2f}%), "
                 f"lost: {', '.join(f'{v} at {t} s' for v, t in lost) or 'none'}, {wall} s of wall time")
    if r == rate:
        score = result["score"]
print("\n".join(lines))
lo, hi = 0.85 * published, 1.15 * published
ok = lo <= score <= hi
print(f"ros-fidelity: mbs 2E3P, {mission_s} s at {rate}x: score {score:.1f}, target {published} +-15% = "
      f"[{lo:.1f}, {hi:.1f}] ({100.0 * (score - published) / published:+.1f}%)")
if died:
    print(f"ros-fidelity: nodes that died before the end: {' '.join(died)}")
print("ros-fidelity: " + ("PASS" if ok else "FAIL"))
sys.exit(0 if ok else 1)
PY
