# Brisa: the two set-up commands are `make demo` and `make test`.
BUILD ?= build
JOBS ?= 2
PY ?= /usr/bin/python3

.PHONY: all deps configure build test demo bench clean

all: build

deps:
	@scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=$(PY)

configure: $(BUILD)/CMakeCache.txt

build: deps configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

demo: build
	@scripts/demo.sh $(BUILD)/bin/brisa

bench: build
	$(BUILD)/bin/brisa bench

clean:
	rm -rf $(BUILD)
