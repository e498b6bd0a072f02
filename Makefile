# The two quick-start commands: `make demo` and `make test`. Each does the set-up itself.
BUILD ?= build

.PHONY: setup demo test bench format clean
setup:
	RAYSET_BUILD_DIR=$(abspath $(BUILD)) scripts/setup.sh

demo: setup
	$(BUILD)/rayset demo -o demo-out

test: setup
	cd $(BUILD) && ctest --output-on-failure

bench: setup
	for b in $(BUILD)/bench/*_bench $(BUILD)/bench/rayset_bench; do echo "== $$b"; $$b; done

format:
	clang-format -i $$(git ls-files '*.h' '*.cc')

clean:
	rm -rf $(BUILD)
