# The ctest slice of `bench --suite safety` and `--suite structures` (tests/bench/safety_slice_test.sh,
# label mission): every inspection strategy, 2E3P, 300 s, on three random structures outside the
# suites' random:1..30, drawn once (Python: random.seed(14); random.sample(range(31, 1001), 3)) so that
# nobody tuned for them. The test checks the safety bar (no collision, every survivor home or holding
# still, every vehicle away from its spawn, no planner error) less the known failures listed in
# safety_slice_known.txt.
name: safety-slice
experiments:
  - name: sample
    scenarios: [random:140, random:661, random:750]
    fleets: [2E3P]
    time_limit_s: 300
    strategies: [caric, caric-reference, frontier, frontier-plus, racer-plus, coverage, cyclops]
