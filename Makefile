# The two set-up commands of the README. Both install missing Debian packages first.
BUILD ?= build
JOBS  ?= $(shell nproc)
CASE  ?= cases/pump_rig.yaml
OUT   ?= results/pump_rig

.PHONY: run test deps configure build clean bench study-loop

deps:
	@./scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > $(BUILD).configure.log 2>&1 || (cat $(BUILD).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

run: build
	@./$(BUILD)/app/tmdfe run $(CASE) -o $(OUT)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	@./$(BUILD)/bench/modal_bench
	@./$(BUILD)/bench/harmonic_bench
	@./$(BUILD)/bench/absorber_bench
	@./$(BUILD)/bench/shell_bench
	@./$(BUILD)/bench/reduced_bench
	@./$(BUILD)/bench/optimiser_bench

# The study's loop on cases/study_rig/ with the bars tmdfe designs (cases/study_rig/README.md).
study-loop: build
	@TMDFE=./$(BUILD)/app/tmdfe ./scripts/study-loop.sh

clean:
	rm -rf $(BUILD) $(BUILD).configure.log
