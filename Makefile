# The two commands of the README: `make demo` and `make test`. Both install what is missing first.
JOBS ?= $(shell nproc)
CLI := build/bin/swarm-inspect

.PHONY: demo test build viewer screenshots deps clean asan fuzz ros ros-test ros-fidelity ros-fidelity-inputs

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake --preset release > /dev/null
	@cmake --build --preset release -j $(JOBS)
	@$(MAKE) --no-print-directory viewer

# The web viewer: npm ci from the committed lock file (only when the lock file changed), then a
# type check and a Vite build into viewer/dist (only when a source changed). Never downloads a browser.
# Skipped, with one line saying why, when Node.js is older than the toolchain needs (scripts/node-check.sh).
VIEWER_SOURCES := $(wildcard viewer/src/*) viewer/index.html viewer/vite.config.ts viewer/tsconfig.json
NODE_PROBLEM := $(shell bash scripts/node-check.sh)
ifeq ($(NODE_PROBLEM),)
viewer: viewer/dist/index.html
else
viewer:
	@echo "viewer: skipped ($(NODE_PROBLEM)); everything else is built and tested"
endif

viewer/node_modules/.npm-ci-stamp: viewer/package-lock.json viewer/package.json
	@cd viewer && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error
	@touch $@

viewer/dist/index.html: viewer/node_modules/.npm-ci-stamp $(VIEWER_SOURCES)
	@cd viewer && npm run --silent build > /dev/null
	@echo "viewer built: viewer/dist"

# The main job on the built-in default scenario: the towers summary, then the seed strategy with two
# explorers and three photographers for 900 s (score, time and one line per vehicle).
demo: build
	@$(CLI) scenario info --scenario towers
	@echo
	@$(CLI) run --scenario towers --fleet 2E3P --strategy caric --time-limit 900 --out out/demo
	@echo
	@echo "read out/demo/report.html, or replay the mission in a browser:"
	@echo "  $(CLI) view out/demo"

# The README's two images (docs/viewer-towers.png, docs/report-towers.png), taken by the viewer test
# on the demo run.
screenshots: demo
	@node viewer/tests/viewer.test.mjs --cli $(CLI) --demo out/demo --docs docs

test: build
	@ctest --preset release -j $(JOBS)

# `swarm-inspect ros`, CARIC's ROS 1 interface (docs/ros.md): ROS 1 from Debian (scripts/install-ros-deps.sh,
# about 1.3 GB), then the ros preset: the release tree build/ with SI_ROS on (only apps/ros and the ros
# command are built anew). The two commands above never need ROS on a machine where make ros has not
# run; after it, SI_ROS stays on in build/'s cache (cmake --preset release -DSI_ROS=OFF turns it off).
ros: deps
	@bash scripts/install-ros-deps.sh
	@cmake --preset ros > /dev/null
	@cmake --build --preset ros -j $(JOBS) --target swarm-inspect bridge_tests cli_tests

# The unmodified CARIC baseline flies in the bridge: towers 2E3P, 240 s of mission at 2x real time
# (tests/ros/baseline_flight_test.sh says what it checks); about 4 minutes with the builds.
ros-test: ros
	@build/bin/bridge_tests --gtest_brief=1
	@build/bin/cli_tests --gtest_brief=1 --gtest_filter='*Ros*'
	@bash tests/ros/baseline_flight_test.sh

# The baseline on CARIC's public site mbs, 2E3P, 852.585 s of mission (about 8 min at 2x): passes when
# its score is within +-15% of CARIC's published 812.354 (tests/ros/fidelity_test.sh; not in CI). The
# inputs (the caric_mission files, the baseline's sources) are checked before make ros: without them,
# one line and exit 2.
ros-fidelity: ros-fidelity-inputs ros
	@bash tests/ros/fidelity_test.sh

ros-fidelity-inputs:
	@bash tests/ros/fidelity_test.sh --inputs-only

# The unit tier (ctest -L unit) under AddressSanitizer + UBSan: modules, tiny-world missions, the golden
# hashes. The long mission tier is a benchmark of the Release build and is not run here.
asan: deps
	@cmake --preset asan > /dev/null
	@cmake --build --preset asan -j $(JOBS)
	@ctest --preset asan -j $(JOBS) -L unit

# libFuzzer on every parser (clang, ASan + UBSan): builds the fuzz preset, writes the seed corpora,
# runs each target FUZZ_SECONDS (JOBS at a time) and fails on any finding; summary in
# build-fuzz/fuzz-summary.txt.
FUZZ_SECONDS ?= 20
fuzz: deps
	@cmake --preset fuzz > /dev/null
	@cmake --build --preset fuzz -j $(JOBS)
	@ctest --preset fuzz -j $(JOBS) --no-tests=ignore
	@FUZZ_SECONDS=$(FUZZ_SECONDS) FUZZ_JOBS=$(JOBS) bash scripts/fuzz.sh

clean:
	@rm -rf build build-dev build-asan build-fuzz viewer/dist
