#!/usr/bin/env bash
# ctest -L slurm: the `quick` suite through a real (one-node, 127.0.0.1) Slurm cluster. `bench --emit
# slurm` writes the job array, `sbatch` submits it, the array is polled until it is gone, `bench collect`
# merges it; the report must equal the one `bench --suite quick` writes on its own (same trials, same
# scores, same comparison; only the wall-time column may differ).
#   usage: slurm_test.sh CLI SOURCE_DIR
set -uo pipefail
cli=$1
src=$2
work=$(mktemp -d /tmp/si-slurm-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() {
  echo "slurm_test: FAIL: $*" >&2
  exit 1
}

"$cli" bench --suite quick --emit slurm --out "$work/slurm" > "$work/emit.txt" || fail "bench --emit slurm"
[ -f "$work/slurm/bench.slurm" ] || fail "no bench.slurm written"
tasks=$(sed -n 's/^#SBATCH --array=0-\([0-9]*\)$/\1/p' "$work/slurm/bench.slurm")
[ "$tasks" = 6 ] || fail "the quick suite has 7 trials; the script's array is 0-${tasks:-?}"

# Submit, then poll the array until it has left the queue (at most 10 minutes).
cat > "$work/submit.sh" <<EOF
set -u
job=\$(sbatch --parsable "$work/slurm/bench.slurm") || exit 1
echo "submitted job \$job" >&2
for _ in \$(seq 1 1200); do
  [ -z "\$(squeue -h -j "\$job" 2>/dev/null)" ] && exit 0
  sleep 0.5
done
echo "the array did not finish in 10 minutes" >&2
exit 1
EOF
bash "$src/scripts/slurm-local.sh" run -- bash "$work/submit.sh" || fail "the Slurm run (see above)"

ls "$work/slurm/trials"/slurm-*.out > /dev/null 2>&1 || fail "no array task wrote its Slurm output"
"$cli" bench collect "$work/slurm" > "$work/collect.txt" || fail "bench collect: $(cat "$work/collect.txt")"
grep -q "7 trials: 7 ok, 0 failed, 0 missing" "$work/collect.txt" || fail "collect: $(tail -3 "$work/collect.txt")"

"$cli" bench --suite quick --jobs 2 --quiet --out "$work/local" > "$work/local.txt" || fail "bench --suite quick"

# summary.csv without its wall-time column; comparison.md as is.
strip_wall() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "wall_time_s") w = i }
           { out = ""; for (i = 1; i <= NF; i++) if (i != w) out = out (out == "" ? "" : ",") $i; print out }' "$1"
}
diff <(strip_wall "$work/slurm/summary.csv") <(strip_wall "$work/local/summary.csv") ||
  fail "summary.csv differs between the Slurm run and the local run"
diff "$work/slurm/comparison.md" "$work/local/comparison.md" || fail "comparison.md differs"
rows=$(($(wc -l < "$work/slurm/summary.csv") - 1))
[ "$rows" = 7 ] || fail "summary.csv has $rows trials, not 7"
ok=$(grep -c ',ok,' "$work/slurm/summary.csv")
[ "$ok" = 7 ] || fail "only $ok of 7 trials are ok"
echo "slurm_test: 7 trials through sbatch, collected; summary and comparison equal to the local run"
