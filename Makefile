# bfsph — top-level pipeline. `make demo` first; `make test` is what CI runs.
#   make help                 this list
#   make deps                 install the Debian packages bfsph needs (idempotent)
#   make configure            configure a Release build in build/ (cmake)
#   make build                configure and build Release into build/
#   make test                 deps + build + every unit and regression test (ctest)
#   make demo                 the seed's case, its first 0.3 s, through all three stages
#   make case NAME=<case> [DX=<m>] [TEND=<s>] [TAG=<t> SET='k=v ...'] [THREADS=<n>]   one case
#                             into runs/<case>-<dx>[-t<end>][-<tag>]/ (SET needs a TAG: its folder)
#   make cases [TEND=<s>] [RUNS=<n>] [THREADS=<n>]   every run of every case's validation.runs (else its own
#                             dx); RUNS=2 runs two at once, one thread each (logs in runs/batch-logs/)
#   make cases SCHEDULER=slurm [PARTITION=<p>] [TIME=<t>] [CPUS=<n>] [TEND=<s>]   the same runs as a
#                             Slurm job array (one task a run, requeued from its checkpoint when
#                             stopped), then make report as a job after them (docs/cluster.md)
#   make cases-status [TEND=<s>]   each run's state (its run.h5) and the batch's jobs in squeue
#   make test-slurm           opt-in: a single-node Slurm on this machine (scripts/slurm_cluster.sh),
#                             three short runs through it, one stopped and requeued (not in test)
#   make bench-still-water    still water over the bump, 5 s -> reports/still_water_bump.txt
#   make alpha-sweep          ppe.alpha over still water and a coarse dam break -> reports/alpha_sweep.md
#   make bench-operators      SPH(2) operator convergence + throughput -> reports/operators.*
#   make case-format          docs/case-format.md's key reference from bfsph-preprocess --list-parameters
#   make fuzz [FUZZ_SECONDS=60 FUZZ_TARGETS=]   libFuzzer on the case file and --set, the bed
#                             tables, CAD beds and the HDF5 readers (clang; not in test)
#   make report               every runs/*/summary.json -> reports/validation.md + reports/plots/
#   make hard-cases           the hard cases (opt-in, long) -> reports/hard_cases.md
#   make peer-cadam [PEER_BED=smooth|staircase PEER_TEND=<s> PEER_OUT=<dir>]   the PySPH peer on
#                             CADAM, scored as bfsph's gauges are (opt-in; needs python3-pysph)
#   make new-case NAME=<name> BED=<profile.csv or CAD file>   scaffold geometries/<name>/
#   make bench [BENCH_ARGS=]  solver performance, 10^4..10^6 particles -> reports/performance.*
#                             (BENCH_ARGS=--quick: three small sizes; --profile: a perf profile;
#                             --reuse: keep sizes/solver runs already measured; --help: all options)
#   make swe-reference NAME=<case> [SWE_ARGS=]   the 1-D shallow-water yardstick of a case's gauges
#   make format               clang-format every source file
#   make clean                remove build/ and build-fuzz/ (runs/ and reports/ stay)

BUILD ?= build
# Threads per solve (default: one per core available; `make cases RUNS=2`: one each).
THREADS ?=
THREADS_ENV := $(if $(THREADS),OMP_NUM_THREADS=$(THREADS))

help:
	@sed -n '2,/^$$/{/^$$/d;s/^# \{0,1\}//;p}' Makefile

JOBS ?= $(shell nproc)
BIN := $(BUILD)/bin
# The validation cases (`make cases`); the hard cases of issue #7 and the benchmark's basin run
# from their own targets and reports.
HARD_CASES := steep_bump dam_break_overturning cadam_long lee_wet_dry noisy_bathymetry basin_million
CASES := $(filter-out $(HARD_CASES) bench_basin,$(notdir $(patsubst %/case.toml,%,$(wildcard geometries/*/case.toml))))

.PHONY: help deps configure build test demo case cases cases-status test-slurm hard-cases peer-cadam bench bench-operators bench-still-water alpha-sweep fuzz report new-case swe-reference case-format format clean

deps:
	@bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DCMAKE_RUNTIME_OUTPUT_DIRECTORY=$(abspath $(BIN))

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 900

# One case, one spacing: runs/<case>-<dx>[-t<end>]/ through all three stages (stages whose inputs
# did not change are skipped). DX defaults to the case's particles.dx, TEND to its time.end.
NAME ?= soares_frazao_2007
DX ?=
TEND ?=
TAG ?=
SET ?=

case: build
	@$(THREADS_ENV) bash scripts/run_case.sh $(NAME) "$(DX)" "$(TEND)" $(BIN) "$(TAG)" '$(SET)'

# The validation batch: each case's validation.runs lists the runs its README reports.
RUNS ?= 1
# SCHEDULER=slurm: the same runs as one Slurm job array (scripts/slurm_cases.sh); CPUS threads a run.
SCHEDULER ?= local
PARTITION ?=
TIME ?=
CPUS ?= 1
cases: build
ifeq ($(SCHEDULER),slurm)
	@bash scripts/slurm_cases.sh $(if $(PARTITION),--partition $(PARTITION)) $(if $(TIME),--time $(TIME)) --cpus $(CPUS) $(BIN) "$(TEND)" $(CASES)
else ifeq ($(SCHEDULER),local)
	@$(THREADS_ENV) RUNS=$(RUNS) bash scripts/run_cases.sh $(BIN) "$(TEND)" $(CASES)
else
	$(error SCHEDULER=$(SCHEDULER): expected local or slurm)
endif

cases-status:
	@bash scripts/slurm_cases.sh --status $(BIN) "$(TEND)" $(CASES)

# Opt-in, never part of `make test`: starts and stops its own single-node Slurm (needs root).
test-slurm: build
	@bash scripts/test_slurm.sh $(BIN)

# The seed's case, short: the first 0.3 s of the dam break, a snapshot every 0.01 s (gauge G2490,
# 0.1 m past the gate, sees the wave arrive), particle plots at 0.1, 0.2 and 0.3 s.
demo: build
	@PLOT_TIMES=0.1,0.2,0.3 bash scripts/run_case.sh soares_frazao_2007 0.005 0.3 $(BIN) demo \
	  'time.output_interval=0.01'

# Still water over the bump for 5 s: the solver issue's hydrostatic benchmark.
bench-still-water: build
	@bash scripts/run_case.sh still_water_bump 0.02 5 $(BIN)
	@/usr/bin/python3 scripts/still_water_metrics.py runs/still_water_bump-0.02-t5 0.3 | tee reports/still_water_bump.txt

bench-operators: build
	OMP_NUM_THREADS=$(JOBS) $(BIN)/bfsph-bench-operators --json reports/operators.json | tee reports/operators.txt

# The ppe.alpha sweep (still water and the L/dx = 20 dam break per alpha) -> reports/alpha_sweep.*
alpha-sweep: build
	@/usr/bin/python3 scripts/alpha_sweep.py $(BIN) runs/alpha_sweep

# The 1D shallow-water yardstick of a case's measured gauges (issue #4; seconds, no build needed):
# e.g. make swe-reference NAME=cadam_bump SWE_ARGS='--n 0,0.0125 --run runs/cadam_bump-0.02-manning'
SWE_ARGS ?=
swe-reference:
	@$(if $(filter command line,$(origin NAME)),,$(error make swe-reference needs NAME=<case>))
	@/usr/bin/python3 scripts/swe_reference.py geometries/$(NAME)/case.toml $(SWE_ARGS)

# Opt-in, never part of `make test`: a separate clang++ build in build-fuzz/ (tests/fuzz/).
FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?=
fuzz: build
	@bash scripts/fuzz.sh build-fuzz $(FUZZ_SECONDS) $(JOBS) $(BIN) $(FUZZ_TARGETS)

# The validation report of whatever is in runs/ (no build needed: reads the run folders).
report:
	@/usr/bin/python3 scripts/report.py --runs runs --geometries geometries --out reports --skip-cases "$(HARD_CASES) bench_basin"

# Opt-in: the peer code (PySPH EDAC) on the CADAM sill case, its gauges scored as bfsph's are
# (scripts/peer_cadam/; needs python3-pysph, which nothing installs): e.g.
#   make peer-cadam PEER_OUT=runs/peer-smooth-0.04 PEER_BED=smooth PEER_TEND=12
PEER_OUT ?= runs/peer-cadam
PEER_DX ?= 0.04
PEER_TEND ?= 12
PEER_BED ?= smooth
peer-cadam:
	@bash scripts/peer_cadam/run.sh $(PEER_OUT) $(PEER_DX) $(PEER_TEND) $(PEER_BED) $(JOBS)

# Opt-in (hours on 2 cores if nothing stops early): every hard case of issue #7 at its own dx,
# each held to its [guard] limits, then their table -> reports/hard_cases.md.
hard-cases: build
	@# A hard case that stops on its guard (exit 3) is a result; anything else stops the batch.
	@for c in $(HARD_CASES); do bash scripts/run_case.sh $$c "" "" $(BIN); s=$$?; \
	  [ $$s -eq 0 ] || [ $$s -eq 3 ] || exit $$s; done
	@/usr/bin/python3 scripts/hard_cases.py --runs runs --out reports $(HARD_CASES)

# A new case from a bed file (a CAD bed needs the built bfsph-preprocess: `make build` first).
BED ?=
new-case:
	@$(if $(filter command line,$(origin NAME)),,$(error make new-case needs NAME=<name>))
	@$(if $(BED),,$(error make new-case needs BED=<profile.csv or CAD file>))
	@/usr/bin/python3 scripts/new_case.py "$(NAME)" "$(BED)" --geometries geometries --preprocess $(BIN)/bfsph-preprocess
# Solver performance (issue #6): scaling 10^4..10^6 particles on 1 thread and all cores, time per
# phase, memory, OpenMP efficiency, PPE solver comparison, targets (about 20 minutes, 2 cores).
BENCH_ARGS ?=
bench: build
	BFSPH_BENCH_FROM_MAKE=1 /usr/bin/python3 scripts/bench.py --bin $(BIN) $(BENCH_ARGS)

# The case keys' reference in docs/case-format.md (a test in `make test` holds it current).
case-format: build
	@/usr/bin/python3 scripts/case_format.py --preprocess $(BIN)/bfsph-preprocess docs/case-format.md

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) build-fuzz
