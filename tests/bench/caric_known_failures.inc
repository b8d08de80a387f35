// The known failures of tests/bench/caric_sites_test.cpp: {site, strategy, check, the issue that fixes it}.
// One line each; remove a line as soon as its check passes (the test then says so).
