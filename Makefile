# The two quick-start commands: `make demo` and `make test`. Each does the set-up itself.
BUILD ?= build
# Sanitizer and fuzzing builds, each in its own folder (docs/testing.md).
ASAN_BUILD ?= build-asan
TSAN_BUILD ?= build-tsan
FUZZ_BUILD ?= build-fuzz
JOBS ?= $(shell nproc)
# Seconds each fuzz target runs (`make fuzz FUZZ_SECONDS=600` for long runs).
FUZZ_SECONDS ?= 20

.PHONY: setup setup-demo demo test fuzz check-sanitizers bench format clean
setup:
	RAYSET_BUILD_DIR=$(abspath $(BUILD)) scripts/setup.sh test

# The demo needs the `rayset` binary only: no tests, no benchmarks, no test packages.
setup-demo:
	RAYSET_BUILD_DIR=$(abspath $(BUILD)) scripts/setup.sh demo

demo: setup-demo
	$(BUILD)/rayset demo -o demo-out

# The suite as built for users. (check-sanitizers is not part of it yet: docs/testing.md.)
test: setup
	cd $(BUILD) && ctest --output-on-failure

# Sanitizer builds: clang at -O1 with line tables (enough for the reports' stacks), no benchmarks;
# ASan's runs print UBSan's stacks and skip assimp's own leak (tools/sanitizers/lsan.supp).
SANITIZER_CMAKE = -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DRAYSET_BUILD_BENCH=OFF
ASAN_ENV = UBSAN_OPTIONS=print_stacktrace=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tools/sanitizers/lsan.supp

# Every parser of outside data under libFuzzer (clang, ASan, UBSan), FUZZ_SECONDS each, in a
# build of its own without the tests (`make fuzz FUZZ_SECONDS=600` for long runs).
fuzz: setup
	cmake -S . -B $(FUZZ_BUILD) $(SANITIZER_CMAKE) -DRAYSET_SANITIZE=address,undefined \
	  -DRAYSET_BUILD_FUZZERS=ON -DRAYSET_BUILD_TESTS=OFF -DRAYSET_FUZZ_SECONDS=$(FUZZ_SECONDS)
	cmake --build $(FUZZ_BUILD) --parallel $(JOBS) --target fuzzers
	cd $(FUZZ_BUILD) && $(ASAN_ENV) ctest --output-on-failure -j $(JOBS)

# The whole suite under ASan + UBSan with every fuzz target run for SANITIZER_FUZZ_SECONDS (one
# build serves both: the libraries carry the fuzzers' coverage instrumentation), then the tests
# of threaded modules (TSAN_MODULES) under TSan, which needs clang's OpenMP runtime to tell it
# about OpenMP's synchronisation (libarcher; GCC's libgomp cannot) and, as archer asks, to
# ignore what uninstrumented libraries (libomp itself, OpenCV, GDAL) do inside. Suppressions and
# exceptions: docs/testing.md.
SANITIZER_FUZZ_SECONDS ?= 10
TSAN_MODULES ?= core stereo render capture
# libomp-dev's libarcher.so, beside clang's resource folder (lib/clang/VERSION) in LLVM's lib/.
ARCHER = $(realpath $(shell clang++ -print-resource-dir)/../../libarcher.so)
check-sanitizers: setup
	cmake -S . -B $(ASAN_BUILD) $(SANITIZER_CMAKE) -DRAYSET_SANITIZE=address,undefined \
	  -DRAYSET_BUILD_FUZZERS=ON -DRAYSET_FUZZ_SECONDS=$(SANITIZER_FUZZ_SECONDS)
	cmake --build $(ASAN_BUILD) --parallel $(JOBS)
	cd $(ASAN_BUILD) && $(ASAN_ENV) ctest --output-on-failure -j $(JOBS)
	cmake -S . -B $(TSAN_BUILD) $(SANITIZER_CMAKE) -DRAYSET_SANITIZE=thread
	cmake --build $(TSAN_BUILD) --parallel $(JOBS) --target $(TSAN_MODULES:%=rayset_%_test)
	test -n "$(ARCHER)" || { echo "check-sanitizers: no libarcher.so (libomp-dev)" >&2; exit 1; }
	for m in $(TSAN_MODULES); do \
	  echo "== TSan: rayset_$${m}_test"; \
	  OMP_TOOL_LIBRARIES=$(ARCHER) TSAN_OPTIONS="halt_on_error=1 ignore_noninstrumented_modules=1" \
	    $(TSAN_BUILD)/src/rayset/$$m/rayset_$${m}_test --gtest_brief=1 || exit 1; \
	done

bench: setup
	for b in $(BUILD)/bench/*_bench $(BUILD)/bench/rayset_bench; do echo "== $$b"; $$b; done

format:
	clang-format -i $$(git ls-files '*.h' '*.cc')

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(TSAN_BUILD) $(FUZZ_BUILD)
