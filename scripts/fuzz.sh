#!/usr/bin/env bash
# Runs every libFuzzer target of the `fuzz` preset (built into build-fuzz/) for FUZZ_SECONDS each on its
# seed corpus, and writes one line per target (executions, findings) to build-fuzz/fuzz-summary.txt.
# Fails if any target found a crash, UB, leak, timeout or out-of-memory input; the input is kept in
# build-fuzz/findings/<target>/.
set -uo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-20}
build=build-fuzz
read -r -a targets < <(tr ';' ' ' < "$build/fuzz-targets.txt")

# Seed corpora: the generated ones (our encoders) plus the hand-written text seeds.
"$build/bin/make_seeds" "$build/corpus" || exit 1
for t in "${targets[@]}"; do
  mkdir -p "$build/corpus/$t"
  if [ -d "fuzz/seeds/$t" ]; then cp fuzz/seeds/"$t"/* "$build/corpus/$t/"; fi
done

summary=$build/fuzz-summary.txt
: > "$summary"
failed=0
start=$(date +%s)
for t in "${targets[@]}"; do
  findings=$build/findings/$t
  mkdir -p "$findings" "$build/logs"
  log=$build/logs/$t.log
  "$build/bin/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$findings/" "$build/corpus/$t" > "$log" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  corpus=$(ls "$build/corpus/$t" | wc -l)
  found=$(ls "$findings" | wc -l)
  if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ]; then
    failed=1
    line="$t: FINDING (exit $rc) after ${execs:-?} executions; inputs in $findings, log $log"
  else
    line="$t: ${execs:-?} executions in ${seconds} s, corpus $corpus inputs, no findings"
  fi
  echo "$line" | tee -a "$summary"
done
echo "total: $(( $(date +%s) - start )) s for ${#targets[@]} targets" | tee -a "$summary"
exit $failed
