# softgl: two commands for a newcomer on Debian 12.
#   make demo   installs what is missing, builds, renders the built-in scene to out/demo.png
#   make test   installs what is missing, builds, runs every test through CTest
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure build demo test test-sanitize test-tsan fuzz bench bench-stages clean format

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -G Ninja $(CMAKE_FLAGS) > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@mkdir -p out
	$(BUILD)/apps/softgl/softgl render -o out/demo.png
	@echo "wrote out/demo.png"

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The whole suite under AddressSanitizer + UndefinedBehaviorSanitizer, in its own build folder.
# Leaks inside Assimp (hostile files make it leak; softgl cannot free them) are suppressed.
test-sanitize: deps
	@cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSOFTGL_SANITIZE=ON \
	  -DSOFTGL_BUILD_BENCH=OFF > /dev/null
	@cmake --build build-asan -j $(JOBS)
	LSAN_OPTIONS=suppressions=$(CURDIR)/fuzz/lsan-assimp.supp \
	  ctest --test-dir build-asan --output-on-failure -j $(JOBS)

# The threaded renderer's tests under ThreadSanitizer, in build-tsan/: the pipeline's Threads
# tests (random scenes of every stage, 1 to 8 threads, and a mesh of several binning chunks).
# Only test_pipeline is built: the rest of the suite draws on one thread, and the GL programs'
# Mesa runs would report llvmpipe's own (uninstrumented) threads.
TSAN_TESTS ?= Threads
test-tsan: deps
	@cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSOFTGL_SANITIZE_THREAD=ON \
	  -DSOFTGL_BUILD_BENCH=OFF > /dev/null
	@cmake --build build-tsan -j $(JOBS) --target test_pipeline
	TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	  ctest --test-dir build-tsan --output-on-failure -j $(JOBS) -R '$(TSAN_TESTS)'

# libFuzzer targets (fuzz/, clang only) in build-fuzz/: each runs FUZZ_SECONDS on a copy of its
# seed corpus (fuzz/corpus/<target>/ is never written), with a fixed -seed so that a run is
# repeatable on one machine, and the target fails on any crash, leak,
# sanitizer report, timeout (10 s) or 2 GiB of memory. Inputs that fail are left in
# build-fuzz/artifacts/<target>/; docs/ROBUSTNESS.md says how to turn them into regression tests.
FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?= fuzz_model_import fuzz_pipeline fuzz_gl
FUZZ_CFLAGS := -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
# Leaks inside Assimp itself (not softgl's) are suppressed; see fuzz/lsan-assimp.supp.
FUZZ_ENV := LSAN_OPTIONS=suppressions=$(CURDIR)/fuzz/lsan-assimp.supp \
	UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
fuzz: deps
	@command -v clang++ > /dev/null && ls /usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a > /dev/null 2>&1 \
	  || { echo "softgl: make fuzz needs clang and libclang-rt-14-dev (apt-get install clang libclang-rt-14-dev)" >&2; exit 1; }
	@CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DSOFTGL_FUZZ=ON -DSOFTGL_BUILD_TESTS=OFF \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" "-DCMAKE_C_FLAGS=$(FUZZ_CFLAGS)" \
	  "-DCMAKE_CXX_FLAGS=$(FUZZ_CFLAGS)" > /dev/null
	@cmake --build build-fuzz -j $(JOBS) --target $(FUZZ_TARGETS)
	@failed=""; for t in $(FUZZ_TARGETS); do \
	  case $$t in fuzz_pipeline|fuzz_gl) max_len=4096;; *) max_len=8192;; esac; \
	  rm -rf build-fuzz/corpus/$$t build-fuzz/artifacts/$$t; \
	  mkdir -p build-fuzz/corpus/$$t build-fuzz/artifacts/$$t; \
	  cp fuzz/corpus/$$t/* build-fuzz/corpus/$$t/; \
	  echo "fuzz: $$t for $(FUZZ_SECONDS) s (log: build-fuzz/$$t.log)"; \
	  if $(FUZZ_ENV) build-fuzz/fuzz/$$t -seed=1 -max_total_time=$(FUZZ_SECONDS) -timeout=10 \
	      -rss_limit_mb=2048 -max_len=$$max_len -print_final_stats=1 \
	      -artifact_prefix=build-fuzz/artifacts/$$t/ build-fuzz/corpus/$$t > build-fuzz/$$t.log 2>&1; then \
	    grep -h -e '^Done' build-fuzz/$$t.log; \
	  else \
	    grep -v -e '^#' -e NEW_FUNC -e '^INFO' build-fuzz/$$t.log | tail -n 40; \
	    echo "fuzz: $$t FAILED; the input is in build-fuzz/artifacts/$$t/" >&2; failed="$$failed $$t"; \
	  fi; \
	done; \
	test -z "$$failed" || { echo "fuzz: failed:$$failed" >&2; exit 1; }

# The whole-frame comparison with Mesa's llvmpipe (docs/PERFORMANCE.md): BENCH_ARGS go to
# bench_frames (--threads, --rounds, --frames, --size, --scenes, --modes, --no-scaling, --tinygl;
# --help lists them).
BENCH_ARGS ?=
bench: build
	$(BUILD)/bench/bench_frames $(BENCH_ARGS)

# The per-stage micro-benchmarks (Google Benchmark); BENCH_ARGS as for any benchmark binary.
bench-stages: build
	$(BUILD)/bench/bench_stages $(BENCH_ARGS)

format:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	rm -rf $(BUILD) build-asan build-fuzz out
