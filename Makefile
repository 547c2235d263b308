# The two set-up commands of the README. Both install missing Debian packages first.
BUILD ?= build
JOBS  ?= $(shell nproc)
CASE  ?= cases/pump_rig.yaml
OUT   ?= results/pump_rig

.PHONY: run test deps configure build clean bench study-loop fuzz sanitize peer-bench petsc-bench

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
	@./$(BUILD)/bench/shell_accuracy_bench
	@./$(BUILD)/bench/reduced_bench
	@./$(BUILD)/bench/optimiser_bench

# The peer benchmark (bench/peer_bench.py): the NAFEMS FV16 plate, N x N MITC4, by tmdfe,
# CalculiX and scipy in one run (installs calculix-ccx and python3-scipy first). Above ~3 GiB
# (N >= 256) run it as `flock /tmp/tmdfe-bigmem.lock make peer-bench N=256` on a shared machine.
N ?= 64
peer-bench: build
	@./scripts/install-bench-deps.sh
	@/usr/bin/python3 bench/peer_bench.py $(N) --tmdfe $(BUILD)/app/tmdfe --work $(BUILD)/peer_bench

# The PETSc backend benchmark (bench/petsc_bench.py): the same FV16 plate by the serial backend
# and by --backend petsc on 1 and 2 MPI ranks, with each rank's memory and factor, and a paper
# extrapolation to N ranks of 24 GiB. N >= 256 under `flock /tmp/tmdfe-bigmem.lock` when shared.
petsc-bench: build
	@/usr/bin/python3 bench/petsc_bench.py $(N) --tmdfe $(BUILD)/app/tmdfe --work $(BUILD)/petsc_bench

# The study's loop on cases/study_rig/ with the bars tmdfe designs (cases/study_rig/README.md).
study-loop: build
	@TMDFE=./$(BUILD)/app/tmdfe ./scripts/study-loop.sh

# libFuzzer targets (clang, own folder build-fuzz/): each reader fuzzed for FUZZ_TIME seconds
# from the seeds in tests/fuzz/corpus/ (scripts/fuzz.sh). `make test` runs a short round.
FUZZ_BUILD ?= build-fuzz
FUZZ_TIME  ?= 300
fuzz: deps
	@JOBS=$(JOBS) ./scripts/fuzz.sh $(FUZZ_BUILD) $(FUZZ_TIME)

# ASan + UBSan build (gcc, -O1, own folder build-asan/) running the test suite, or, with
# SANITIZE_TARGETS="exe1 exe2 ...", building only those test executables (and what they link)
# and running exactly their tests (each test is labelled with its executable: ctest -L).
# Every object gets the same flags, EIGEN_MALLOC_ALREADY_ALIGNED included, so Eigen's
# aligned allocations match across them (mixed settings make ASan report false bad frees).
# The libFuzzer round (label fuzz_run) has its own clang build and is left out here.
# The PETSc backend is left out too (-DTMDFE_WITH_PETSC=OFF): OpenMPI's own allocations are
# not ASan-clean, so its leak reports would drown ours.
SAN_BUILD      ?= build-asan
SAN_FLAGS      := -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer \
                  -fno-sanitize-recover=undefined -DEIGEN_MALLOC_ALREADY_ALIGNED=1
SANITIZE_TARGETS ?= all
empty :=
space := $(empty) $(empty)
SAN_LABELS := $(if $(filter all,$(SANITIZE_TARGETS)),.,^($(subst $(space),|,$(strip $(SANITIZE_TARGETS))))$$)
sanitize: deps
	@cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=None -DTMDFE_FUZZ_SECONDS=0 -DTMDFE_WITH_PETSC=OFF \
	  -DCMAKE_CXX_FLAGS="$(SAN_FLAGS)" -DCMAKE_C_FLAGS="$(SAN_FLAGS)" \
	  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
	  > $(SAN_BUILD).configure.log 2>&1 || (cat $(SAN_BUILD).configure.log; exit 1)
	@cmake --build $(SAN_BUILD) -j $(JOBS) --target $(SANITIZE_TARGETS)
	@cd $(SAN_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS) -L '$(SAN_LABELS)' -LE '^fuzz_run$$'

clean:
	rm -rf $(BUILD) $(BUILD).configure.log $(FUZZ_BUILD) $(SAN_BUILD) $(SAN_BUILD).configure.log
