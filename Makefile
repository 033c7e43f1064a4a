# polywall's two everyday commands: `make report` and `make test`. Each installs what is missing,
# configures build/ (Release), builds and runs.
BUILD      ?= build
JOBS       ?= $(shell nproc)
CMAKE_ARGS ?=

# Debian 12 packages the build, the tests and the report need.
PACKAGES := cmake g++ make pkg-config libeigen3-dev nlohmann-json3-dev libfmt-dev \
            libgtest-dev libgmock-dev libbenchmark-dev libosmesa6-dev libegl-dev libegl-mesa0 libgl-dev \
            libgles-dev libcairo2-dev libpango1.0-dev libpng-dev fonts-dejavu-core ffmpeg chromium \
            python3-numpy
# polywall sweep's Slurm test: a private single-node cluster (munged, slurmctld, slurmd, sbatch).
PACKAGES += slurmd slurmctld slurm-client munge

# clang-format for `make format-check`.
PACKAGES += clang-format
# The Python module and its tests; dpkg-shlibdeps (dpkg-dev) for the .deb's Depends.
PACKAGES += pybind11-dev python3-dev python3-pytest dpkg-dev

.PHONY: all deps configure build report sweep suite mps test test-sanitize bench update-golden format-check deb fuzz clean

all: build

deps:
	@missing=$$(for p in $(PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing:" $$missing; \
	    apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $$missing; \
	  else \
	    echo "missing Debian packages; run:"; echo "  sudo apt-get update && sudo apt-get install -y" $$missing; exit 1; \
	  fi; \
	fi

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

report: build
	@./$(BUILD)/app/polywall report --out out/report

# The shipped robustness study (sweeps/paper-robustness.json: 220 runs) and its report; prints index.html's path.
sweep: build
	@./$(BUILD)/app/polywall sweep sweeps/paper-robustness.json --report

# The scenario suite (scenarios/suite/, docs/suite.md): one report with the summary across
# scenarios, without videos (eleven of them would triple the time). Prints the path of index.html.
suite: build
	@./$(BUILD)/app/polywall report --no-video --out out/suite scenarios/suite/*.json

# The MPS pressure between robots (docs/model.md, "MPS pressure between robots"): the sweep over the distributed
# solve's rounds (sweeps/mps-rounds.json), then one report with the paper's two scenarios beside their mps
# central and mps distributed versions (scenarios/mps/) and the sweep's section. Prints index.html's path.
mps: build
	@./$(BUILD)/app/polywall sweep sweeps/mps-rounds.json --out out/sweeps/mps-rounds
	@./$(BUILD)/app/polywall report --no-video --out out/mps --sweep out/sweeps/mps-rounds \
	  scenarios/paper-three-obstacles.json scenarios/mps/paper-three-obstacles-mps-*.json \
	  scenarios/paper-diamond.json scenarios/mps/paper-diamond-mps-*.json

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The tests again under AddressSanitizer and UndefinedBehaviorSanitizer, in build-sanitize/. The paper-scale
# runs (label slow) stay out: under ASan they take minutes and test nothing the small ones do not.
test-sanitize: configure-sanitize
	@cmake --build build-sanitize -j $(JOBS)
	@cd build-sanitize && ASAN_OPTIONS=detect_leaks=0 ctest --output-on-failure -j $(JOBS) -LE slow

# A .deb of polywall for /usr (CPack), in $(BUILD)/deb/; its Depends are the runtime packages.
.PHONY: deb
deb: build
	@cd $(BUILD) && cpack -G DEB > /dev/null && ls "$$PWD"/deb/polywall_*.deb

# Every libFuzzer target (tests/fuzz) for FUZZ_SECONDS each, from the sanitizer build (build-sanitize/);
# prints each target's executions, coverage and findings, and fails on a finding.
PACKAGES += clang libfuzzer-14-dev libclang-rt-14-dev
# FUZZ_JOBS targets at a time, each on its own core (CI: 2).
FUZZ_SECONDS ?= 600
FUZZ_JOBS ?= 1
fuzz: configure-sanitize
	@cmake --build build-sanitize -j $(JOBS) --target polywall_fuzzers
	@FUZZ_JOBS=$(FUZZ_JOBS) tests/fuzz/run_fuzzers.sh build-sanitize $(FUZZ_SECONDS)

# One clang build for `make fuzz` and `make test-sanitize`: ASan, UBSan and libFuzzer's coverage on every
# file, the fuzzers beside the tests, so CI compiles polywall with sanitizers once. -O1 -g1 (line tables
# only) keeps the reports' file:line. The libraries are a unity build (batches of a target's files compiled
# as one: docs/tests.md "CI", CMakeLists.txt). `make build` stays one file per object (CI asks for unity there
# too), so that every file is still compiled on its own includes before it is committed. A build-sanitize/
# configured with gcc (before) is configured afresh.
.PHONY: configure-sanitize
configure-sanitize: deps
	@grep -qs '^CMAKE_CXX_COMPILER:.*clang' build-sanitize/CMakeCache.txt || rm -f build-sanitize/CMakeCache.txt
	@CC=clang CXX=clang++ cmake -S . -B build-sanitize -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
	  -DPOLYWALL_SANITIZE=ON -DPOLYWALL_FUZZ=ON -DPOLYWALL_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON >/dev/null

bench: build
	@./$(BUILD)/bench/polywall_bench

# polywall against MODEL.md in NumPy with SciPy's cKDTree (bench/compare_numpy.py), on the paper's diamond,
# one thread each: prints both steps/s and the ratio. BENCH_STEPS steps each (the NumPy side takes ~20 s).
PACKAGES += python3-scipy
BENCH_STEPS ?= 3000
.PHONY: bench-compare
bench-compare: build
	@/usr/bin/python3 bench/compare_numpy.py $(BUILD)/app/polywall scenarios/paper-diamond.json \
	  --method polygon_wall --steps $(BENCH_STEPS)

# What `polywall run` costs beyond its steps (bench/run_overhead.py): the whole command's CPU time against
# the same steps through the Python module, on the paper diamond, one method and one thread; prints the
# ratio of each of ROUNDS rounds and their median.
ROUNDS ?= 10
.PHONY: bench-run-overhead
bench-run-overhead: build
	@/usr/bin/python3 bench/run_overhead.py $(BUILD)/app/polywall $(BUILD)/python scenarios/paper-diamond.json \
	  --method polygon_wall --rounds $(ROUNDS)

update-golden: build
	@cmake --build $(BUILD) --target update-golden

# Fails, naming the files and lines, when clang-format (Debian's, .clang-format: 110 columns) would change
# any tracked C++ file.
format-check: deps
	@git ls-files -z '*.cpp' '*.h' | xargs -0 clang-format --dry-run --Werror

clean:
	rm -rf $(BUILD) build-sanitize build-fuzz
