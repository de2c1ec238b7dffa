# Quick start: `make demo` and `make test`. Both install the Debian packages that are
# missing (as root, with apt-get), configure, build, then run.
BUILD_DIR ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
PACKAGES := cmake make g++ libgtest-dev nlohmann-json3-dev libcli11-dev libtomlplusplus-dev \
  libeigen3-dev libopencv-dev gnuplot-nox jq

.PHONY: deps build demo test bench format clean

deps:
	@missing=""; for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	fi

build: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The main job on its built-in default: the P-Steel test of the study, end to end.
demo: build
	./$(BUILD_DIR)/repose run P-Steel

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	./$(BUILD_DIR)/repose bench --out $(BUILD_DIR)/bench.json

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp' '*.inc')

clean:
	rm -rf $(BUILD_DIR)
