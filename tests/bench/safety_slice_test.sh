#!/usr/bin/env bash
# ctest -L mission: a slice of `bench --suite safety` and `--suite structures`
# (tests/bench/safety_slice.yaml): every inspection strategy on a sample of random structures nobody
# tuned for, 2E3P, 300 s. Fails unless the safety bar holds (no collision of any kind, every survivor
# home or holding still, every vehicle away from its spawn at some time, no failed trial or planner
# error) and each CLAIM ("coverage > caric") holds on every structure of the sample (its row in
# structures.md reads "N of N").
# Known failures (each naming the issue that fixes it) are listed in KNOWN_FILE.
#   usage: safety_slice_test.sh CLI SUITE_FILE KNOWN_FILE [CLAIM ...]
set -uo pipefail
cli=$1
suite=$2
known=$3
shift 3
work=$(mktemp -d /tmp/si-safety-slice.XXXXXX)
trap 'rm -rf "$work"' EXIT
"$cli" bench --suite "$suite" --jobs 2 --quiet --out "$work/out" > "$work/report.txt" 2>&1 || {
  cat "$work/report.txt" >&2
  echo "safety_slice_test: FAIL: bench exited with an error" >&2
  exit 1
}
sed -n '/^| strategy |/,/^safety:/p' "$work/report.txt"
# The bar, less the known failures: each line of KNOWN ("<issue that fixes it> | <trial's line>") must
# be a line of the report's "Trials that miss the bar", and every such line must be known. A known
# failure that no longer happens fails too, so that its mark goes as soon as it can.
actual=$(grep -E '^- [0-9]{3}-' "$work/report.txt" | sed 's/^- //' | sort || true)
expected=$( (grep -v '^#' "$known" | grep -v '^[[:space:]]*$' || true) | sed 's/^[^|]*| //' | sort)
unexpected=$(comm -23 <(echo "$actual") <(echo "$expected") | grep -v '^$' || true)
gone=$(comm -13 <(echo "$actual") <(echo "$expected") | grep -v '^$' || true)
if [ -n "$unexpected" ]; then
  echo "safety_slice_test: trials that miss the safety bar and are not known failures:" >&2
  echo "$unexpected" >&2
fi
if [ -n "$gone" ]; then
  echo "safety_slice_test: known failures that no longer happen (remove them from $known):" >&2
  echo "$gone" >&2
fi
if [ -n "$unexpected$gone" ]; then
  echo "safety_slice_test: FAIL" >&2
  exit 1
fi
[ -z "$expected" ] || echo "safety_slice_test: $(echo "$expected" | wc -l) known failures, as listed in $known"
# Every trial ran (no silent pass on an empty suite).
trials=$(($(wc -l < "$work/out/summary.csv") - 1))
expected=$(grep -c ',ok,' "$work/out/summary.csv")
[ "$trials" -gt 0 ] && [ "$trials" = "$expected" ] || {
  echo "safety_slice_test: FAIL: $expected of $trials trials ok" >&2
  exit 1
}
for claim in "$@"; do
  row=$(grep -F "| $claim |" "$work/out/structures.md" || true)
  echo "${row:-no row for: $claim}"
  echo "$row" | grep -Eq '\| ([0-9]+) of \1 \|' || {
    echo "safety_slice_test: FAIL: '$claim' does not hold on every structure of the sample" >&2
    exit 1
  }
done
echo "safety_slice_test: $trials trials, bar met, $# claims hold on every structure"
