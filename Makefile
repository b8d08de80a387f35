# The two commands of the README: `make demo` and `make test`. Both install what is missing first.
JOBS ?= $(shell nproc)
CLI := build/bin/swarm-inspect

.PHONY: demo test build deps clean asan

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake --preset release > /dev/null
	@cmake --build --preset release -j $(JOBS)

# The main job on the built-in default scenario: the towers summary, then the seed strategy with two
# explorers and three photographers for 900 s (score, time and one line per vehicle).
demo: build
	@$(CLI) scenario info --scenario towers
	@echo
	@$(CLI) run --scenario towers --fleet 2E3P --strategy caric --time-limit 900 --out out/demo

test: build
	@ctest --preset release -j $(JOBS)

asan: deps
	@cmake --preset asan > /dev/null
	@cmake --build --preset asan -j $(JOBS)
	@ctest --preset asan -j $(JOBS)

clean:
	@rm -rf build build-dev build-asan
