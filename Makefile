# polywall's two everyday commands: `make report` and `make test`. Each installs what is missing,
# configures build/ (Release), builds and runs.
BUILD      ?= build
JOBS       ?= $(shell nproc)
CMAKE_ARGS ?=

# Debian 12 packages, one list per purpose; each target installs the lists it needs, and no more
# (docs/installing.md). `make report` on a fresh machine must not wait for Slurm, Chromium or clang.
# build: the compiler and what the polywall binaries link, and the fonts the renderer draws text with.
BUILD_PACKAGES   := cmake g++ make pkg-config libeigen3-dev nlohmann-json3-dev libfmt-dev \
                    libosmesa6-dev libegl-dev libegl-mesa0 libgl-dev libcairo2-dev libpango1.0-dev libpng-dev \
                    fonts-dejavu-core
# report: what `polywall report` runs besides itself (the videos' encoder).
REPORT_PACKAGES  := ffmpeg
# test: the test and benchmark frameworks and the Python module's build (TEST_BUILD_PACKAGES: what a full
# configure looks for), then what the tests run: NumPy and pytest, and Chromium for the report's page.
TEST_BUILD_PACKAGES := libgtest-dev libgmock-dev libbenchmark-dev pybind11-dev python3-dev
TEST_PACKAGES    := $(TEST_BUILD_PACKAGES) python3-numpy python3-pytest chromium
# cluster: polywall sweep's Slurm test, a private single-node cluster (munged, slurmctld, slurmd, sbatch).
CLUSTER_PACKAGES := slurmd slurmctld slurm-client munge
# package: dpkg-shlibdeps (dpkg-dev) for the .deb's Depends.
PACKAGE_PACKAGES := dpkg-dev
# fuzz: clang, libFuzzer and the sanitizer runtimes (`make fuzz`, `make test-sanitize`).
FUZZ_PACKAGES    := clang libfuzzer-14-dev libclang-rt-14-dev
# format: clang-format for `make format-check`.
FORMAT_PACKAGES  := clang-format
# bench: NumPy, SciPy's cKDTree and Numba for `make bench-compare`'s Python sides and `make
# bench-run-overhead`.
BENCH_PACKAGES   := python3-numpy python3-scipy python3-numba
ALL_PACKAGES     := $(BUILD_PACKAGES) $(REPORT_PACKAGES) $(TEST_PACKAGES) $(CLUSTER_PACKAGES) \
                    $(PACKAGE_PACKAGES) $(FUZZ_PACKAGES) $(FORMAT_PACKAGES) $(BENCH_PACKAGES)

# $(call missing,LIST): a shell command that prints the packages of LIST not installed.
missing = for p in $(1); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; done
# $(call install,LIST): installs what LIST lacks with apt-get as root; otherwise prints the line and fails.
# dpkg's --force-unsafe-io skips its fsync of every file unpacked: on a shared or slow disk that is most
# of the install's time (docs/installing.md), and a crash mid-install is repaired by installing again.
define install
@missing=$$($(call missing,$(1))); \
if [ -n "$$missing" ]; then \
  if [ "$$(id -u)" = 0 ]; then \
    echo "installing:" $$missing; \
    apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
      -o Dpkg::Options::=--force-unsafe-io $$missing; \
  else \
    echo "missing Debian packages; run:"; echo "  sudo apt-get update && sudo apt-get install -y" $$missing; exit 1; \
  fi; \
fi
endef

.PHONY: all deps deps-build deps-report deps-test deps-fuzz deps-sanitize deps-package deps-format deps-bench \
        configure configure-report build build-polywall report sweep suite compare mps safety test test-sanitize bench bench-rvo2 \
        update-golden format-check deb fuzz clean

all: build

# Every list at once.
deps:
	$(call install,$(ALL_PACKAGES))
# What a full build compiles against (the tests, benchmarks and Python module included).
deps-build:
	$(call install,$(BUILD_PACKAGES) $(TEST_BUILD_PACKAGES))
deps-report:
	$(call install,$(BUILD_PACKAGES) $(REPORT_PACKAGES))
deps-test:
	$(call install,$(BUILD_PACKAGES) $(REPORT_PACKAGES) $(TEST_PACKAGES) $(CLUSTER_PACKAGES) $(PACKAGE_PACKAGES))
deps-fuzz:
	$(call install,$(BUILD_PACKAGES) $(TEST_BUILD_PACKAGES) $(FUZZ_PACKAGES))
deps-sanitize:
	$(call install,$(BUILD_PACKAGES) $(REPORT_PACKAGES) $(TEST_PACKAGES) $(CLUSTER_PACKAGES) $(PACKAGE_PACKAGES) \
	               $(FUZZ_PACKAGES))
deps-package:
	$(call install,$(PACKAGE_PACKAGES))
deps-format:
	$(call install,$(FORMAT_PACKAGES))
deps-bench:
	$(call install,$(BENCH_PACKAGES))

# One file per object (CMAKE_UNITY_BUILD=OFF) unless CMAKE_ARGS says otherwise (CI does), so that every
# file is compiled on its own includes before it is committed.
configure: deps-build
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DPOLYWALL_BUILD_TESTS=ON -DPOLYWALL_BUILD_BENCH=ON \
	  -DPOLYWALL_BUILD_PYTHON=ON -DCMAKE_UNITY_BUILD=OFF $(CMAKE_ARGS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The report's configure: the tests, benchmarks and Python module are configured only where what they
# compile against is installed, so that a fresh machine needs only the report's lists, and a developer's
# build/ (with every package) is configured exactly as `make configure` leaves it, with nothing built again.
# Without them (a user's first report) the libraries are a unity build, which halves their compile time;
# a later `make test` configures them one file per object again.
configure-report: deps-report
	@if [ -z "$$($(call missing,$(TEST_BUILD_PACKAGES)))" ]; then all=ON; unity=OFF; else all=OFF; unity=ON; fi; \
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DPOLYWALL_BUILD_TESTS=$$all -DPOLYWALL_BUILD_BENCH=$$all \
	  -DPOLYWALL_BUILD_PYTHON=$$all -DCMAKE_UNITY_BUILD=$$unity $(CMAKE_ARGS) >/dev/null

# The polywall binaries (polywall and polywall-draw) and build/share/polywall, which they read at run time.
build-polywall: configure-report
	@cmake --build $(BUILD) -j $(JOBS) --target polywall

report: build-polywall
	@./$(BUILD)/app/polywall report --out out/report

# The shipped robustness study (sweeps/paper-robustness.json: 220 runs) and its report; prints index.html's path.
sweep: build-polywall
	@./$(BUILD)/app/polywall sweep sweeps/paper-robustness.json --report

# The scenario suite (scenarios/suite/, docs/suite.md): one report with the summary across
# scenarios, without videos (eleven of them would triple the time). Prints the path of index.html.
suite: build-polywall
	@./$(BUILD)/app/polywall report --no-video --out out/suite scenarios/suite/*.json

# Contenders (docs/scenarios.md, "Contenders"; scenarios/compare/): the u-trap, the paper's diamond and its
# three obstacles, each as four contenders (polygon_wall straight, filtered, filtered and guided, and the
# potential method over MPS distributed), in one report without videos. Prints the path of index.html.
compare: build-polywall
	@./$(BUILD)/app/polywall report --no-video --out out/compare scenarios/compare/*.json

# The MPS pressure between robots (docs/implementation.md, "MPS pressure between robots"): the sweep over the
# distributed solve's rounds (sweeps/mps-rounds.json), then one report with the paper's two scenarios beside
# their mps central and mps distributed versions (scenarios/mps/) and the sweep's section. Prints index.html's
# path.
mps: build-polywall
	@./$(BUILD)/app/polywall sweep sweeps/mps-rounds.json --out out/sweeps/mps-rounds
	@./$(BUILD)/app/polywall report --no-video --out out/mps --sweep out/sweeps/mps-rounds \
	  scenarios/paper-three-obstacles.json scenarios/mps/paper-three-obstacles-mps-*.json \
	  scenarios/paper-diamond.json scenarios/mps/paper-diamond-mps-*.json

# The safety filter (docs/safety.md): the matrix study (sweeps/safety-suite.json: the paper's two scenarios
# and the suite, both methods, Gaussian and MPS distributed, filter off and on), then one report with the
# paper's two scenarios beside their filtered versions (scenarios/safety/) and the sweep's matrix. Prints
# index.html's path.
safety: build-polywall
	@./$(BUILD)/app/polywall sweep sweeps/safety-suite.json --out out/sweeps/safety-suite
	@./$(BUILD)/app/polywall report --no-video --out out/safety --sweep out/sweeps/safety-suite \
	  scenarios/paper-three-obstacles.json scenarios/safety/paper-three-obstacles-safety.json \
	  scenarios/paper-diamond.json scenarios/safety/paper-diamond-safety.json

# Every test: installs the test, cluster and package lists too, and builds everything.
test: deps-test build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The tests again under AddressSanitizer and UndefinedBehaviorSanitizer, in build-sanitize/. The paper-scale
# runs (label slow) stay out: under ASan they take minutes and test nothing the small ones do not.
test-sanitize: deps-sanitize configure-sanitize
	@cmake --build build-sanitize -j $(JOBS)
	@cd build-sanitize && ASAN_OPTIONS=detect_leaks=0 ctest --output-on-failure -j $(JOBS) -LE slow

# A .deb of polywall for /usr (CPack), in $(BUILD)/deb/; its Depends are the runtime packages.
deb: deps-package build
	@cd $(BUILD) && cpack -G DEB > /dev/null && ls "$$PWD"/deb/polywall_*.deb

# Every libFuzzer target (tests/fuzz) for FUZZ_SECONDS each, from the sanitizer build (build-sanitize/);
# prints each target's executions, coverage and findings, and fails on a finding.
# FUZZ_JOBS targets at a time, each on its own core (CI: 2).
FUZZ_SECONDS ?= 600
FUZZ_JOBS ?= 1
fuzz: deps-fuzz configure-sanitize
	@cmake --build build-sanitize -j $(JOBS) --target polywall_fuzzers
	@FUZZ_JOBS=$(FUZZ_JOBS) tests/fuzz/run_fuzzers.sh build-sanitize $(FUZZ_SECONDS)

# One clang build for `make fuzz` and `make test-sanitize`: ASan, UBSan and libFuzzer's coverage on every
# file, the fuzzers beside the tests, so CI compiles polywall with sanitizers once. -O1 -g1 (line tables
# only) keeps the reports' file:line. The libraries are a unity build (batches of a target's files compiled
# as one: docs/tests.md "CI", CMakeLists.txt). `make build` stays one file per object (CI asks for unity there
# too), so that every file is still compiled on its own includes before it is committed. A build-sanitize/
# configured with gcc (before) is configured afresh. Its packages are installed by the target that asks for it.
.PHONY: configure-sanitize
configure-sanitize:
	@grep -qs '^CMAKE_CXX_COMPILER:.*clang' build-sanitize/CMakeCache.txt || rm -f build-sanitize/CMakeCache.txt
	@CC=clang CXX=clang++ cmake -S . -B build-sanitize -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
	  -DPOLYWALL_SANITIZE=ON -DPOLYWALL_FUZZ=ON -DPOLYWALL_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON >/dev/null

bench: build
	@./$(BUILD)/bench/polywall_bench

# polywall against docs/model.md in NumPy with SciPy's cKDTree and in Numba with a cell list, the strongest Python
# a user would write (bench/compare_numpy.py), on the paper's diamond, one thread each: prints the three
# side by side (Numba's compile time apart) and checks they end within 1e-9. BENCH_STEPS steps each (the
# NumPy side takes ~20 s).
BENCH_STEPS ?= 3000
.PHONY: bench-compare
bench-compare: deps-bench build
	@/usr/bin/python3 bench/compare_numpy.py $(BUILD)/app/polywall scenarios/paper-diamond.json \
	  --method polygon_wall --steps $(BENCH_STEPS)

# polywall's ORCA beside RVO2 2.0.3 itself (bench/rvo2_compare.cpp), built from RVO2's source folder, which
# stays outside the repository (RVO2_DIR: a checkout or release archive of snape/RVO2): the paper diamond
# and the three obstacles, the same parameters and preferred velocities, one thread each; prints the time
# a step and the metrics side by side.
.PHONY: bench-rvo2
bench-rvo2: configure
	@test -n "$(RVO2_DIR)" || { echo "make bench-rvo2: give RVO2_DIR=<RVO2 2.0.3 source folder>" >&2; exit 2; }
	@cmake -S . -B $(BUILD) -DPOLYWALL_RVO2_DIR=$(abspath $(RVO2_DIR)) >/dev/null
	@cmake --build $(BUILD) -j$(JOBS) --target polywall_rvo2_compare
	@./$(BUILD)/bench/polywall_rvo2_compare scenarios/paper-diamond.json scenarios/paper-three-obstacles.json
	@./$(BUILD)/bench/polywall_rvo2_compare --circle

# What `polywall run` costs beyond its steps (bench/run_overhead.py): the whole command's CPU time against
# the same steps through the Python module, on the paper diamond, one method and one thread; prints the
# ratio of each of ROUNDS rounds and their median.
ROUNDS ?= 10
.PHONY: bench-run-overhead
bench-run-overhead: deps-bench build
	@/usr/bin/python3 bench/run_overhead.py $(BUILD)/app/polywall $(BUILD)/python scenarios/paper-diamond.json \
	  --method polygon_wall --rounds $(ROUNDS)

# A user's own method (docs/python.md, "Your own controller"; docs/scenarios.md, "Your own method"): a
# Python controller's overhead a step beside a step's bookkeeping alone (bench/controller_overhead.py over
# bench/controller_bench.cpp), and importing a 3000-step, 1600-robot trajectory with its metrics beside
# a built-in run's metrics pass (bench/import_bench.cpp).
.PHONY: bench-own-method
bench-own-method: build
	@PYTHONPATH=$(BUILD)/python /usr/bin/python3 bench/controller_overhead.py $(BUILD)/bench/polywall_bench
	@./$(BUILD)/bench/polywall_bench --benchmark_filter='BM_ImportTrajectoryMetrics|BM_BuiltInMetricsPass'

update-golden: build
	@cmake --build $(BUILD) --target update-golden

# Fails, naming the files and lines, when clang-format (Debian's, .clang-format: 110 columns) would change
# any tracked C++ file.
format-check: deps-format
	@git ls-files -z '*.cpp' '*.h' | xargs -0 clang-format --dry-run --Werror

clean:
	rm -rf $(BUILD) build-sanitize build-fuzz
