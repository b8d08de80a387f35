name: cov-eval
experiments:
  - name: random
    scenarios: [random:1..30]
    fleets: [2E3P]
    time_limit_s: 300
    strategies: [coverage]
  - name: builtins
    scenarios: [towers, cranes]
    fleets: [""]
    time_limit_s: 0
    strategies: [coverage]
  - name: caric
    scenarios: [mbs, crane]
    fleets: [2E3P]
    time_limit_s: 0
    strategies: [coverage]
  - name: crane180
    scenarios: [crane]
    fleets: [2E3P]
    time_limit_s: 180
    strategies: [coverage]
