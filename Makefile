# Thin wrapper around CMake.
#   make            Release build into build/ (build/diskimpact, build/libdiskimpact.{a,so}, examples)
#   make test       everything CI runs: the Release suite, the MPI build's suite (the CLI only),
#                   the ASan/UBSan build's fast tests (labels slow, heavy, nosan excluded: docs/testing.md),
#                   and a 20 s fuzz of the parsers
#   make test-fast  the Release suite only
#   make demo       the main job (see README)
#   make bench      the benchmarks of bench/README.md
#   make fuzz       fuzz the parsers for FUZZ_SECONDS (default 60)
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?=
FUZZ_SECONDS ?= 60

.PHONY: all configure test test-fast test-mpi test-sanitize demo bench fuzz clean

all: configure
	cmake --build $(BUILD) -j$(JOBS)

configure:
	@test -f $(BUILD)/CMakeCache.txt || cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

test-fast: all
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

test-mpi:
	@test -f build-mpi/CMakeCache.txt || cmake -S . -B build-mpi -DCMAKE_BUILD_TYPE=Release -DDI_ENABLE_MPI=ON
	cmake --build build-mpi -j$(JOBS) --target diskimpact_cli
	cd build-mpi && ctest --output-on-failure -j$(JOBS) -L mpi

test-sanitize:
	@test -f build-asan/CMakeCache.txt || cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDI_SANITIZE=ON -DDI_BUILD_BENCH=OFF
	cmake --build build-asan -j$(JOBS)
	cd build-asan && UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 \
	  ctest --output-on-failure -j$(JOBS) -LE 'slow|heavy|nosan'

test: test-fast test-mpi test-sanitize
	bash fuzz/run.sh 20

demo: all
	bash scripts/demo.sh $(BUILD)

bench: all
	bash bench/run.sh $(BUILD)

fuzz:
	bash fuzz/run.sh $(FUZZ_SECONDS)

clean:
	rm -rf $(BUILD) build-mpi build-asan
