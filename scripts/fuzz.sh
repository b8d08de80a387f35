#!/usr/bin/env bash
# Runs every libFuzzer target of the `fuzz` preset (built into build-fuzz/ by `make fuzz`)
# for FUZZ_SECONDS each on its seed corpus, FUZZ_JOBS targets at a time (default: the number of cores),
# and writes one line per target (executions, findings) to build-fuzz/fuzz-summary.txt. Fails if any
# target found a crash, UB, leak, timeout or out-of-memory input; the input is kept in
# build-fuzz/findings/<target>/.
set -uo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-20}
jobs=${FUZZ_JOBS:-$(nproc)}
build=${FUZZ_BUILD:-build-fuzz}
if [ ! -f "$build/fuzz-targets.txt" ]; then
  echo "fuzz: $build has no fuzz targets; build it with make fuzz" >&2
  exit 2
fi
read -r -a targets < <(tr ';' ' ' < "$build/fuzz-targets.txt")

# Seed corpora: the generated ones (our encoders) plus the hand-written text seeds.
"$build/bin/make_seeds" "$build/corpus" || exit 1
for t in "${targets[@]}"; do
  mkdir -p "$build/corpus/$t"
  if [ -d "fuzz/seeds/$t" ]; then cp fuzz/seeds/"$t"/* "$build/corpus/$t/"; fi
done

# One target: its line goes to $build/logs/<target>.line, its status is the exit code.
fuzz_one() {
  local t=$1 findings=$build/findings/$1 log=$build/logs/$1.log rc execs corpus found line
  mkdir -p "$findings"
  "$build/bin/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$findings/" "$build/corpus/$t" > "$log" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  corpus=$(ls "$build/corpus/$t" | wc -l)
  found=$(ls "$findings" | wc -l)
  if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ]; then
    line="$t: FINDING (exit $rc) after ${execs:-?} executions; inputs in $findings, log $log"
    rc=1
  else
    line="$t: ${execs:-?} executions in ${seconds} s, corpus $corpus inputs, no findings"
  fi
  echo "$line" > "$build/logs/$t.line"
  echo "$line"
  return "$rc"
}

mkdir -p "$build/logs"
start=$(date +%s)
failed=0
running=0
for t in "${targets[@]}"; do
  fuzz_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || failed=1
    running=$((running - 1))
  fi
done
while [ "$running" -gt 0 ]; do
  wait -n || failed=1
  running=$((running - 1))
done

summary=$build/fuzz-summary.txt
for t in "${targets[@]}"; do cat "$build/logs/$t.line"; done > "$summary"
echo "total: $(( $(date +%s) - start )) s for ${#targets[@]} targets, $jobs at a time" | tee -a "$summary"
exit $failed
