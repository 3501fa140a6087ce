# Brisa: the two set-up commands are `make demo` and `make test`.
BUILD ?= build
JOBS ?= 2
PY ?= /usr/bin/python3

.PHONY: all deps configure build test demo bench validation-report install-python clean

all: build

deps:
	@scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=$(PY) -DPYTHON_EXECUTABLE=$(PY)

configure: $(BUILD)/CMakeCache.txt

build: deps configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

demo: build
	@scripts/demo.sh $(BUILD)/bin/brisa

bench: build
	$(BUILD)/bin/brisa bench

# Regenerates the committed validation report (docs/validation/: report.md and
# figures; validation.json stays local). Run it whenever the physics changes.
validation-report: build
	rm -rf docs/validation
	$(BUILD)/bin/brisa validate --out docs/validation

# The Python package (with its data) into $(PY)'s site-packages; no pip needed.
# PYTHON_PREFIX=DIR installs into DIR instead (e.g. a user directory on PYTHONPATH).
install-python: build
	@scripts/install-python.sh $(PY) $(BUILD)/python/brisa data $(PYTHON_PREFIX)

clean:
	rm -rf $(BUILD)
