# thermodem: the two commands of the README, plus helpers.
#   make run    install deps, configure, build (Release), run the main job
#   make test   the same bootstrap, then the whole test suite
#   make build  bootstrap and build only
BUILD_DIR ?= build/release
JOBS ?= $(shell nproc)

.PHONY: deps configure build run test clean format test-asan fuzz mutate

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake --preset release >/dev/null

build: configure
	@cmake --build --preset release -j $(JOBS)

run: build
	$(BUILD_DIR)/tdem study --out runs/study --force

test: build
	@ctest --preset release -j $(JOBS)

test-asan: deps
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan -j $(JOBS)
	@ctest --preset asan -j $(JOBS)

# libFuzzer on the scenario loader for FUZZ_SECONDS (build/fuzz, clang; not part of test)
FUZZ_SECONDS ?= 60
fuzz: deps
	@bash scripts/fuzz.sh $(FUZZ_SECONDS)

# one-line physics mutations (tests/mutations/*.tsv), each on a scratch copy: every one must
# make a test fail (not part of test; about 2 minutes per mutation on 2 cores)
mutate: deps
	@/usr/bin/python3 scripts/mutate.py

format:
	@find src apps tests bench -name '*.hpp' -o -name '*.cpp' | xargs clang-format -i

clean:
	rm -rf build
