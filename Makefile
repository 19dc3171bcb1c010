# Thin wrapper: every target installs what is missing (scripts/install-deps.sh), then builds.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
PY := /usr/bin/python3

.PHONY: all deps build demo test bench bench-cases validate sanitize fuzz package format clean

all: build

deps:
	bash scripts/install-deps.sh

build: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/bin/muppm run cases/demo-wave-2d.yaml --out out/demo-wave-2d
	$(PY) tools/plot_fields.py out/demo-wave-2d
	@echo "demo: results in out/demo-wave-2d (fields.pvd for ParaView, figures/*.png, series.csv, run.log)"

# The verification cases on 2 processes (label mpi_validate) are make validate's.
test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE mpi_validate

bench: build
	bash bench/run.sh $(BUILD)/bin/muppm

bench-cases: build
	WHOLE=1 bash bench/run.sh $(BUILD)/bin/muppm

validate: build
	cd $(BUILD) && ctest --output-on-failure -L verification -V | grep -E "^[0-9]-D|^dim|Passed|Failed|tests passed"
	cd $(BUILD) && ctest --output-on-failure -L mpi_validate
	bash scripts/fuzz-case-reader.sh
	bash scripts/validate-v8-matrix.sh $(BUILD)/bin/muppm
	bash scripts/validate-hydraulic-fracture.sh $(BUILD)/bin/muppm
	bash scripts/validate-examples.sh $(BUILD)/bin/muppm

# A Debian package of the install tree (CPack): $(BUILD)/muppm_<version>_<arch>.deb.
package: build
	cd $(BUILD) && cpack -G DEB

# Formats every C++ file in place (CI fails on unformatted ones: scripts/check-format.sh).
format:
	bash scripts/check-format.sh --fix

# The unit and verification tests under AddressSanitizer + UBSan (build-asan/; CI runs it).
sanitize: deps
	bash scripts/sanitize-tests.sh

# The case reader's fuzz target for FUZZ_SECONDS (default 120; build-fuzz/, clang + libFuzzer).
fuzz: deps
	bash scripts/fuzz-case-reader.sh

clean:
	rm -rf $(BUILD) build-asan build-fuzz out
