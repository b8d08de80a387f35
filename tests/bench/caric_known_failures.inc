// The known failures of tests/bench/caric_sites_test.cpp: {site, strategy, check, the issue that fixes it}.
// One line each; remove a line as soon as its check passes (the test then says so).
{"mbs", "caric-reference", Check::kNoCollision, "issue 27 (changi and nanyang meet at 323 s)"},
{"mbs", "coverage", Check::kNoCollision, "issue 26 (raffles and changi, both touring, meet at 671.2 s, 60 m up)"},
