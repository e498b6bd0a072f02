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

test: setup
	cd $(BUILD) && ctest --output-on-failure

# Every parser of outside data under libFuzzer (clang, ASan, UBSan), FUZZ_SECONDS each. Needs
# clang, libclang-rt-14-dev and libomp-dev (not yet in scripts/packages.txt: see docs/testing.md).
fuzz: setup
	cmake -S . -B $(FUZZ_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_COMPILER=clang++ -DRAYSET_SANITIZE=address,undefined \
	  -DRAYSET_BUILD_FUZZERS=ON -DRAYSET_BUILD_TESTS=OFF -DRAYSET_BUILD_BENCH=OFF \
	  -DRAYSET_FUZZ_SECONDS=$(FUZZ_SECONDS)
	cmake --build $(FUZZ_BUILD) --parallel $(JOBS) --target fuzzers
	cd $(FUZZ_BUILD) && ctest --output-on-failure -j $(JOBS)

# The test suite under ASan + UBSan (GCC), and its threaded parts under TSan (clang, whose
# OpenMP runtime tells TSan about its synchronisation through libarcher).
check-sanitizers: setup
	cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DRAYSET_SANITIZE=address,undefined -DRAYSET_BUILD_BENCH=OFF
	cmake --build $(ASAN_BUILD) --parallel $(JOBS)
	cd $(ASAN_BUILD) && ctest --output-on-failure -j $(JOBS)
	cmake -S . -B $(TSAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_COMPILER=clang++ -DRAYSET_SANITIZE=thread -DRAYSET_BUILD_BENCH=OFF
	cmake --build $(TSAN_BUILD) --parallel $(JOBS)
	cd $(TSAN_BUILD) && OMP_TOOL_LIBRARIES=libarcher.so TSAN_OPTIONS=halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS)

bench: setup
	for b in $(BUILD)/bench/*_bench $(BUILD)/bench/rayset_bench; do echo "== $$b"; $$b; done

format:
	clang-format -i $$(git ls-files '*.h' '*.cc')

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(TSAN_BUILD) $(FUZZ_BUILD)
