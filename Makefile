# hairlod: the two commands are `make demo` and `make test`; both set up a
# fresh Debian machine first (`make deps`), then build with CMake + ccache.

# Every Debian package the project needs, in one place.
DEBIAN_PACKAGES := \
  g++ make cmake pkg-config ccache \
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev \
  libeigen3-dev libfcl-dev libccd-dev libassimp-dev libopenmesh-dev \
  libgtest-dev googletest libcli11-dev nlohmann-json3-dev libstb-dev libtinygltf-dev \
  python3-matplotlib libegl-dev libopengl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri nodejs \
  libglfw3-dev xvfb xauth libbullet-dev \
  assimp-testmodels

# `make fuzz` alone: clang and its libFuzzer/sanitizer runtime.
FUZZ_PACKAGES := clang libclang-rt-14-dev
FUZZ_SECONDS ?= 60

PRESET ?= release
# Each preset's own folder, as CMakePresets.json names it: build/, build-dev/, build-asan/.
BUILD_DIR := $(if $(filter release,$(PRESET)),build,build-$(PRESET))
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
DEMO_OUT := results/demo

.PHONY: all deps install-packages deps-npm configure build demo test test-asan fuzz clean help

all: build

help:
	@echo "make demo   install dependencies, build, preprocess the built-in synthetic head, simulate 3 s of head shake on it"
	@echo "make test   install dependencies, build, run every test (ctest)"
	@echo "make deps   install the Debian packages listed in this Makefile (apt-get)"
	@echo "make build  configure and build into $(BUILD_DIR)/ (PRESET=$(PRESET))"
	@echo "make test-asan  the unit tests built and run under AddressSanitizer and UBSan (build-asan/)"
	@echo "make fuzz   build the libFuzzer targets (clang, build-fuzz/) and run each for FUZZ_SECONDS=$(FUZZ_SECONDS) s"

# Installs only what is missing; prints one line and does nothing otherwise.
deps:
	@$(MAKE) --no-print-directory install-packages PACKAGES="$(DEBIAN_PACKAGES)"

install-packages:
	@missing=""; \
	for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -z "$$missing" ]; then echo "deps: all $(words $(PACKAGES)) Debian packages present"; \
	else echo "deps: installing$$missing"; \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get update -q && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $$missing; \
	fi

# The Khronos glTF validator (npm) goes into the build tree, for the tests.
GLTF_VALIDATOR := $(BUILD_DIR)/tools/node_modules/gltf-validator
GLTF_VALIDATOR_VERSION := 2.0.0-dev.3.10

deps-npm: deps
	@[ -d $(GLTF_VALIDATOR) ] || npm install --prefix $(BUILD_DIR)/tools --no-save --no-audit --no-fund \
	  gltf-validator@$(GLTF_VALIDATOR_VERSION)

# Configured again when the presets changed since (a changed preset's flags
# reach an existing build folder).
configure: deps-npm
	@[ -f $(BUILD_DIR)/CMakeCache.txt ] && [ $(BUILD_DIR)/CMakeCache.txt -nt CMakePresets.json ] || cmake --preset $(PRESET)

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The built-in default head is generated at build time into $(BUILD_DIR)/assets/.
DEFAULT_HEAD := $(BUILD_DIR)/assets/synthetic_head.obj

# The package itself (a few MB) stays in the build tree; its manifest and
# quality picture are the committed results.
demo: build
	@mkdir -p $(DEMO_OUT)
	$(BUILD_DIR)/bin/scalp_tools inspect $(DEFAULT_HEAD)
	$(BUILD_DIR)/bin/scalp_tools inspect $(DEFAULT_HEAD) --json > $(DEMO_OUT)/inspect_synthetic_head.json
	$(BUILD_DIR)/bin/scalp_tools preprocess --input $(DEFAULT_HEAD) --out $(BUILD_DIR)/demo/package --report
	cp $(BUILD_DIR)/demo/package/manifest.json $(BUILD_DIR)/demo/package/quality.png $(DEMO_OUT)/
	$(BUILD_DIR)/bin/scalp_tools render $(BUILD_DIR)/demo/package --out $(DEMO_OUT)/render.png --view all --size 640x640
	$(BUILD_DIR)/bin/scalp_tools hair-textures --out $(DEMO_OUT)
	$(BUILD_DIR)/bin/hairsim run --scene assets/scenes/demo_shake.json --out $(BUILD_DIR)/demo/shake
	@mkdir -p $(DEMO_OUT)/shake
	cp $(BUILD_DIR)/demo/shake/frame_*.png $(BUILD_DIR)/demo/shake/view_*.png $(BUILD_DIR)/demo/shake/scene.json $(DEMO_OUT)/shake/
	@echo "demo: package in $(BUILD_DIR)/demo/package, head-shake frames in $(BUILD_DIR)/demo/shake; manifest, quality.png, renders and shake frames in $(DEMO_OUT)/"

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The unit tests (the gtest executables, ctest label `unit`) once more under
# AddressSanitizer and UBSan; a UBSan report fails its test. Not the CLI
# tests, nor the unit tests listed in tests/asan_excluded.txt (over 3 s in
# release, minutes each under ASan; results/reliability/README.md). LeakSanitizer
# is off here: Mesa's llvmpipe driver, which EGL loads for the render tests,
# leaks 112 bytes in a module it has unloaded, which LSan cannot name (the
# fuzz targets run with it on).
ASAN_UNIT_TESTS := hairlod_tests hairlod_physics_tests hairlod_native_tests
ASAN_EXCLUDED := $(shell grep -v '^\#' tests/asan_excluded.txt | sed 's/[.]/[.]/g; s/^/^/; s/$$/$$/' | paste -sd'|')
test-asan:
	@$(MAKE) --no-print-directory PRESET=asan configure
	cmake --build build-asan -j $(JOBS) --target $(ASAN_UNIT_TESTS)
	cd build-asan && ASAN_OPTIONS=detect_leaks=0:max_allocation_size_mb=2048 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -L unit -E '$(ASAN_EXCLUDED)' --timeout 1500

# libFuzzer targets (tests/fuzz/), each run for FUZZ_SECONDS; a crash fails.
fuzz: deps
	@$(MAKE) --no-print-directory install-packages PACKAGES="$(FUZZ_PACKAGES)"
	@[ -f build-fuzz/CMakeCache.txt ] && [ build-fuzz/CMakeCache.txt -nt CMakePresets.json ] || cmake --preset fuzz
	cmake --build build-fuzz -j $(JOBS) --target fuzz_all
	JOBS=$(JOBS) tests/fuzz/run.sh build-fuzz $(FUZZ_SECONDS)

clean:
	rm -rf $(BUILD_DIR) build-dev build-asan build-fuzz
