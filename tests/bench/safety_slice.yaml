# The ctest slice of `bench --suite safety` (tests/bench/safety_slice_test.sh, label mission): the first
# random structures, 2E3P, 300 s, for the strategies that meet the safety bar on the whole suite (README,
# "Safety"). A strategy joins when its full-suite row shows no collision and no survivor moving.
name: safety-slice
experiments:
  - name: random
    scenarios: [random:1..3]
    fleets: [2E3P]
    time_limit_s: 300
    strategies: [caric, caric-reference, racer-plus, coverage]
