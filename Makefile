# Thin wrapper over CMake. `make test` and `make reproduce` do all set-up on a fresh
# Debian 12 machine: install the Debian packages (only those missing), configure, build.
BUILD    ?= build
JOBS     ?= $(shell nproc)
CTEST_ARGS ?=
PROFILE  ?= quick

.PHONY: all deps configure build test test-all reproduce bench clean

all: build

deps:
	@./scripts/install-deps.sh

$(BUILD)/build.ninja: CMakeLists.txt | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

configure: deps $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# Default test set: everything except the `slow` label.
test: build
	ctest --test-dir $(BUILD) -j $(JOBS) --output-on-failure -LE slow $(CTEST_ARGS)

# Including the long physics runs.
test-all: build
	ctest --test-dir $(BUILD) -j $(JOBS) --output-on-failure $(CTEST_ARGS)

# PROFILE=quick (default, ~25 min on 2 cores, measured), workstation (hours) or paper (a cluster job);
# reproduce/profiles/README.md. Resumable: run it again and only what is missing is computed.
reproduce: build
	PROFILE=$(PROFILE) ./reproduce/run.sh $(abspath $(BUILD))

bench: build
	./bench/run.sh $(BUILD)

clean:
	rm -rf $(BUILD)
