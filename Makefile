# Thin wrapper around CMake: `make` builds (Release) into build/, `make test`
# builds and runs ctest, `make demo` runs the main job.
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?=

.PHONY: all configure test demo bench clean

all: configure
	cmake --build $(BUILD) -j$(JOBS)

configure:
	@test -f $(BUILD)/CMakeCache.txt || cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

test: all
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

demo: all
	bash scripts/demo.sh $(BUILD)

bench: all
	bash bench/run.sh $(BUILD)

clean:
	rm -rf $(BUILD)
