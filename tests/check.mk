# The tests (make check, make check-fast), the benchmarks and the fuzzers.

# C unit tests (tests/NAME.c) and shell tests (tests/NAME.sh), in run order.
C_TESTS = test-modes test-frequencies test-perturb test-galerkin test-spectrum \
          test-beats test-out test-lists
FUZZERS = fuzz-params fuzz-table
SH_TESTS = test-datum test-report-text test-checks test-params test-tables test-outputs test-stft \
           test-sigma-match test-report-facts test-envelope test-atlas test-continuum test-continuum-facts test-atlas-facts test-robust test-repeat test-make test-settings test-inputs test-scripts
# Tests of the pipeline's outputs in data/ and report/ (release build only;
# test-browser loads the report in headless Chromium), and of the CVODE
# build against Debian's library.
PIPELINE_TESTS = check-published check-certificates check-matching check-spectra test-browser test-sundials
# A new user's first run, in clean trees of its own (release build only):
# `make deps GOAL` installs before any step starts, and the cheap goals
# the README names build alone (GOALS_CHEAP; make check-goals builds every
# documented goal so, GOALS_DOCUMENTED).
TREE_TESTS = test-first-run test-cases
# Tests that make check-all adds to the release suite for their time:
# twenty tries of two makes at once in one tree, and a case made by make
# case and inside make figures (which makes the paper's cases too).
SLOW_TESTS = test-concurrent test-case-identity
GOALS_CHEAP = fig01 table3 fig06
GOALS_DOCUMENTED = all fig01 fig06 fig14 table1 table2 table3 table4 histories readings matching figures report \
    atlas-quick check-fast bench-quick data/continuum/$(firstword $(CASES))-nm.dat

# Every certified match (PUBLISHED_DATA: report/report.mk).
CERTIFIED_DATA = $(foreach c,$(CASES),data/$c-match.dat) $(READING_DATA)
# The curves the matching figure draws (report/report.mk).
MATCH_CURVES = $(foreach c,$(PUBLISHED_CASES),data/$c-pm1-tau.dat)
# One build's whole suite: unit, program, bad-input and robustness tests,
# and in the release build the published values and the certificates of
# the pipeline's outputs.  The sanitizer build tests its own programs and
# never touches data/: the pipeline is the release build's.
ifeq ($(SANITIZE),1)
check-suite: check-fast
else
check-suite: test-deps all $(addprefix $(BUILD)/tests/,$(C_TESTS)) $(PUBLISHED_DATA) $(CERTIFIED_DATA) \
             report/report.html report/timings.html report/reading-notes.html
	BIN=$(BIN) TESTBIN=$(BUILD)/tests CERTIFIED='$(CERTIFIED_DATA)' GOALS_CHEAP='$(GOALS_CHEAP)' MATCH_CURVES='$(MATCH_CURVES)' \
	    sh tests/run.sh $(C_TESTS) $(SH_TESTS) $(PIPELINE_TESTS) $(TREE_TESTS) $(CHECK_SLOW)
check-suite: $(BUILD)/debian-cvode/galerkin-integrate
endif

# make check-fast: the unit and program tests alone, no pipeline output
# needed (seconds: the edit-test loop).
check-fast: test-deps all $(addprefix $(BUILD)/tests/,$(C_TESTS))
	BIN=$(BIN) TESTBIN=$(BUILD)/tests sh tests/run.sh $(C_TESTS) $(SH_TESTS)

# tests/test-sundials.sh: galerkin-integrate linked against Debian's CVODE
# (the shared libraries of the same version, by their sonames; make deps
# installs them), with our build's headers, writes the certificate runs'
# rows of ours.
DEBIAN_CVODE = -l:libsundials_cvode.so.6 -l:libsundials_sunlinsoldense.so.4.4.1 \
               -l:libsundials_sunmatrixdense.so.4 -l:libsundials_nvecserial.so.6
$(BUILD)/debian-cvode/galerkin-integrate: $(BUILD)/galerkin-integrate.o $(BUILD)/id/galerkin-integrate.o \
        $(BUILD)/libcore.a | test-deps
	$(call step,LD,$(CC) $(LDFLAGS) -o $@ $^ $(DEBIAN_CVODE) $(filter-out $(SUNDIALS_LIBS),$(LDLIBS_CORE)))

check-fuzz: $(addprefix build/fuzz/,$(FUZZERS))
	FUZZ_SECONDS=$(FUZZ_SHORT) FUZZERS="$(FUZZERS)" sh tests/run.sh fuzz

# make check: the suite, a short fuzz run and the replay of every input
# that ever crashed a fuzzer, closing with one "N passed, N failed" line
# for all of them; within two minutes in a built tree.  make check-all:
# the same with SLOW_TESTS, the suite again under ASan and UBSan and
# FUZZ_LONG seconds of each fuzzer: what make check leaves out for its
# time (about five minutes more).
# make check SANITIZE=1: the sanitizer suite alone.
FUZZ_SHORT = 3
FUZZ_LONG = 15
ifeq ($(SANITIZE),1)
check: check-suite
else
# The pipeline's outputs are the release suite's prerequisites; after it,
# nothing of make check may touch them (tests/outputs-unchanged.sh).
check check-all:
	@mkdir -p build && rm -f build/check-counts
	+@$(MAKE) check-suite COUNTS=$(CURDIR)/build/check-counts $(if $(filter check-all,$@),CHECK_SLOW='$(SLOW_TESTS)')
	@sh tests/outputs-unchanged.sh snapshot build/outputs.before
	$(if $(filter check-all,$@),+@$(MAKE) check-suite SANITIZE=1 COUNTS=$(CURDIR)/build/check-counts)
	+@$(MAKE) check-fuzz COUNTS=$(CURDIR)/build/check-counts FUZZ_SHORT=$(if $(filter check-all,$@),$(FUZZ_LONG),$(FUZZ_SHORT))
	@sh tests/outputs-unchanged.sh compare build/outputs.before >> build/check-counts
	@awk '{ p += $$1; f += $$2 } END { print "total: " p " passed, " f " failed"; exit f > 0 }' build/check-counts
endif

# Performance is measured here, never in the tests: each benchmark times
# its baseline in the same process and reports a ratio.  Every benchmark
# runs and prints its ratio; the target fails after all of them if one
# missed its goal.
#   bench-quick     the per-program ratios, in under a minute
#   bench           the same in full, with the work-precision table and
#                   figure of the integrators (build/bench/)
#   bench-pipeline  clones the repository twice and rebuilds the whole
#                   pipeline in each (serial and -j2), minutes
BENCH_BIN = $(addprefix $(BUILD)/tests/,bench-perturb bench-galerkin)
# The galerkin bench's goal is the Figure 14 case, at its file's settings.
run_benches = status=0; for b in $1; do BENCH_CASE=$(call case_par,$(call case_of_figure,fig14)) $$b || status=1; done
bench-quick: $(BENCH_BIN)
	@$(call run_benches,$(BUILD)/tests/bench-perturb "$(BUILD)/tests/bench-galerkin quick"); exit $$status
bench: $(BENCH_BIN)
	@mkdir -p build/bench
	@$(call run_benches,$(BUILD)/tests/bench-perturb "$(BUILD)/tests/bench-galerkin -o build/bench/work-precision.dat"); \
	    sh figures/plot.sh png build/bench/work-precision.png figures/work-precision.gp \
	    && echo "bench: work-precision figure in build/bench/work-precision.png" || status=1; exit $$status
# Its makes, too, are a user's at the top level (see check-slurm).
bench-pipeline:
	$(as_top_level) sh tests/bench-pipeline.sh

# libFuzzer (clang) with ASan and UBSan on the two parsers that read user
# files.  `make fuzz` runs each for FUZZ_SECONDS; inputs that ever crashed
# go into tests/fuzz/regressions and are replayed by `make check`
# (tests/fuzz.sh).
FUZZ_SECONDS = 120
FUZZ_CORE = $(filter-out solvers/core/version.c,$(wildcard solvers/core/*.c))
FUZZ_CFLAGS = -std=c11 -D_XOPEN_SOURCE=700 -g -O1 -fsanitize=fuzzer,address,undefined \
              -fno-sanitize-recover=all
build/fuzz/%: tests/fuzz/%.c tests/fuzz/fuzz.h $(FUZZ_CORE) $(CORE_HEADERS) $(SUNDIALS_STAMP) | test-deps
	$(call step,FUZZ,clang $(FUZZ_CFLAGS) $(CPPFLAGS) -o $@ $< $(FUZZ_CORE) solvers/core/version.c $(LDLIBS_CORE))

fuzz: $(addprefix build/fuzz/,$(FUZZERS))
	sh tests/fuzz.sh $(FUZZ_SECONDS) $(FUZZERS)


# make check-goals: every documented goal built alone, each in a clean
# clone of HEAD of its own (tests/goals-alone.sh; about ten minutes).
check-goals:
	@sh tests/goals-alone.sh $(GOALS_DOCUMENTED)
# make check-fresh: the README's two commands in a fresh minimal Debian
# root (tests/check-fresh.sh, logs in build/fresh/): before any change to
# the dependencies, the quick start or CI.  It downloads and installs
# several hundred packages and runs the whole suite: not part of check.
check-fresh:
	@$(call install_missing,debootstrap)
	@sh tests/check-fresh.sh

# make check-slurm: the quick atlas on a real single-node Slurm started
# here (tests/check-slurm.sh), as job steps of one allocation, identical to
# make's own; and on a small atlas, -j1, -j2 and Slurm jobs byte-identical,
# and a job cancelled with scancel costs exactly its point on a rerun.
# Named with check (`make check check-slurm`), it runs after it: make -j
# would otherwise run the two side by side.  Its makes are a user's, at
# the top level, with their own jobs and progress, not sub-makes of this one.
check-slurm: $(if $(filter check,$(MAKECMDGOALS)),check)
	+@$(MAKE) all report/atlas-quick.html
	@$(call install_missing,$(SLURM_PACKAGES))
	@$(as_top_level) sh tests/check-slurm.sh

.PHONY: check check-all check-fast check-suite check-fuzz check-slurm check-goals check-fresh bench bench-quick bench-pipeline fuzz
