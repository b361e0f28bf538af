# Thin wrapper over CMake. `make test` and `make reproduce` do all set-up on a fresh
# Debian 12 machine: install the Debian packages (only those missing), configure, build.
BUILD    ?= build
JOBS     ?= $(shell nproc)
CTEST_ARGS ?=
PROFILE  ?= quick

.PHONY: all deps configure build test test-all test-sanitize reproduce bench clean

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

# The unit and physics tests under AddressSanitizer + UndefinedBehaviorSanitizer, in their
# own build directory; any finding (memory error, leak, UB) fails its test. Third-party leaks
# are suppressed, each with its reason, in tests/sanitize/.
SAN_BUILD ?= build-sanitize
SAN_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1 \
          LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp:print_suppressions=0 \
          UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=$(CURDIR)/tests/sanitize/ubsan.supp
$(SAN_BUILD)/build.ninja: CMakeLists.txt cmake/CgcmSanitize.cmake | deps
	cmake -S . -B $(SAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCGCM_SANITIZE=address,undefined

test-sanitize: deps $(SAN_BUILD)/build.ninja
	cmake --build $(SAN_BUILD) -j $(JOBS)
	$(SAN_ENV) ctest --test-dir $(SAN_BUILD) -j $(JOBS) --output-on-failure -L 'unit|physics' -LE slow $(CTEST_ARGS)

# PROFILE=quick (default, ~10 min on 2 cores, measured: 9 min 11 s), workstation (hours) or paper (a cluster job);
# reproduce/profiles/README.md. Resumable: run it again and only what is missing is computed.
reproduce: build
	PROFILE=$(PROFILE) ./reproduce/run.sh $(abspath $(BUILD))

bench: build
	./bench/run.sh $(BUILD)

clean:
	rm -rf $(BUILD) $(SAN_BUILD)
