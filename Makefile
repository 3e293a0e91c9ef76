# The dependency graph of the reproduction:
#   params/ -> data/ (solvers in bin/) -> figures/ and report/ tables.
# `make deps figures` on a fresh Debian machine, then `make check`.

.DELETE_ON_ERROR:
.SUFFIXES:
.SECONDARY:
MAKEFLAGS += --no-builtin-rules

CFLAGS = -std=c11 -O2 -Wall -Wextra -pedantic -D_XOPEN_SOURCE=700
CPPFLAGS = -Isolvers
SUNDIALS = -lsundials_cvode -lsundials_sunlinsoldense \
           -lsundials_sunmatrixdense -lsundials_nvecserial
# Debian ships no pkg-config file for SUNDIALS: linked explicitly.
LDLIBS_CORE = $(SUNDIALS) -lfftw3 -lgsl -lgslcblas -llapacke -llapack -lblas -lm

# SANITIZE=1 builds everything with ASan and UBSan into its own tree, so the
# two builds never mix objects.
ifeq ($(SANITIZE),1)
CFLAGS += -g -O1 -fsanitize=address,undefined -fno-sanitize-recover=all \
          -fno-omit-frame-pointer
LDFLAGS += -fsanitize=address,undefined
BUILD = build/sanitize
BIN = build/sanitize/bin
else
BUILD = build/release
BIN = bin
endif

# Only the commit, not "-dirty": editing a parameter file must rebuild what
# depends on it, not every program and so every output.
VERSION := $(shell git describe --always --tags 2>/dev/null || echo unknown)

# Lists used in prerequisites must be defined before the rules that use
# them: make expands prerequisites as it reads.
FIGURES = fig01 fig02 fig03 fig04 fig05 fig06 fig07 fig08 fig09 fig10 \
          fig11 fig12 fig13 fig14 fig15 fig16 fig17
PROGRAMS = fem-frequencies perturb-elliptic galerkin-integrate stft sigma-match \
           envelope atlas-plan atlas-point atlas-collect
CORE_OBJ = $(patsubst solvers/core/%.c,$(BUILD)/core/%.o,\
             $(wildcard solvers/core/*.c))
# C unit tests (tests/NAME.c) and shell tests (tests/NAME.sh), in run order.
C_TESTS = test-modes test-frequencies test-perturb test-galerkin test-spectrum \
          test-beats test-out
FUZZERS = fuzz-params fuzz-table
SH_TESTS = test-stft test-sigma-match test-envelope test-atlas test-bad-input \
           test-hardening test-robust test-repeat
# Tests of the pipeline's outputs in data/ and report/ (release build only;
# test-browser loads the report in headless Chromium).
PIPELINE_TESTS = check-published check-certificates test-browser

all: $(addprefix $(BIN)/,$(PROGRAMS))

# ---------------------------------------------------------------- build ---
$(BUILD)/core/%.o: solvers/core/%.c $(wildcard solvers/core/*.h)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

# The stamp is brought up to date as the Makefile is read, not by a FORCEd
# rule, so that an up-to-date tree answers `make -q` with 0 and `make -n`
# with nothing, while a new commit still rebuilds what its version reaches.
$(shell mkdir -p $(BUILD) && { echo '$(VERSION)' | cmp -s - $(BUILD)/version.stamp || \
    echo '$(VERSION)' > $(BUILD)/version.stamp; })

$(BUILD)/core/version.o: solvers/core/version.c $(BUILD)/version.stamp
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) -DPROJECT_VERSION='"$(VERSION)"' -c -o $@ $<

$(BUILD)/libcore.a: $(CORE_OBJ)
	$(AR) rcs $@ $^

$(BUILD)/%.o: solvers/%.c $(wildcard solvers/core/*.h)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

$(BIN)/%: $(BUILD)/%.o $(BUILD)/libcore.a
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $^ $(LDLIBS_CORE)

$(BUILD)/tests/%.o: tests/%.c tests/check.h $(wildcard solvers/core/*.h)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Itests $(CFLAGS) -c -o $@ $<

$(BUILD)/tests/%: $(BUILD)/tests/%.o $(BUILD)/libcore.a
	$(CC) $(LDFLAGS) -o $@ $^ -lquadmath $(LDLIBS_CORE)

# ----------------------------------------------------------------- data ---
data/table3-%.dat: params/table3-%.par $(BIN)/fem-frequencies
	@mkdir -p $(@D)
	$(BIN)/fem-frequencies -q -o $@ $<

data/pm1-%.dat: params/pm1-%.par $(BIN)/perturb-elliptic
	@mkdir -p $(@D)
	$(BIN)/perturb-elliptic -q -o $@ $<

# LAUNCH: a command prefix for the integrations and matches, empty here
# (e.g. LAUNCH='srun -n1 -c1 --quiet' inside a Slurm allocation).
LAUNCH =

# Convergence certificates: the recipe of a match file $@ of the history
# $3, the run of the parameter file $1 with the arguments $2.  The same run
# is repeated at a hundredth of its tolerances, and with CVODE Adams (the
# independent second integrator) at a thousandth, since CVODE is the less
# accurate of the two at equal tolerance; into temporary files beside $@;
# sigma-match measures all three and certifies the match when the beat
# period changes by less than tau_tolerance.  The temporaries go whatever
# the outcome.
# certificate_runs, the two runs alone, also serves the atlas's points.
comma := ,
certificate_runs = $(LAUNCH) $(BIN)/galerkin-integrate -q -o $@.tmp.tight $1 $2 tolerance_scale=0.01 && \
	$(LAUNCH) $(BIN)/galerkin-integrate -q -o $@.tmp.second $1 $2 method=adams tolerance_scale=0.001
certified_match = $(call certificate_runs,$1,$2) && \
	$(LAUNCH) $(BIN)/sigma-match -q -o $@ $1 in=$3 certify=$@.tmp.tight$(comma)$@.tmp.second
# $(call html_page,TITLE): the HTML $@ of the Markdown $<, where pandoc
# is installed (make deps installs it): one title (the Markdown's own; TITLE
# only names the page), a contents list, images without pandoc's repeated
# "Figure N" captions, and report/report.css.
html_page = if command -v pandoc >/dev/null; then \
	    pandoc -s --toc --toc-depth=2 -f markdown-implicit_figures \
	        --metadata pagetitle="$1" --css report.css -o $@ $<; \
	else echo "pandoc not installed: no HTML report"; fi
# $(call with_temporaries,COMMANDS): removes $@.tmp.* whatever the outcome,
# an interruption included; the status is the commands'.
with_temporaries = trap 'rm -f $@.tmp.*' EXIT; trap 'exit 129' HUP; \
	trap 'exit 130' INT; trap 'exit 143' TERM; $1

# The time histories of Figures 2-5 and 14-17: one parameter file per case
# feeds the numerical model, the beat-period match (Algorithm 4.1), the
# perturbation solution at the matched sigma, and the spectra.
CASES = fig02-03 fig04-05 fig14-15 fig16-17
lookup = $$(awk -v column='\#$(1)' -v row=- -f tests/lookup.awk $(2))

# A history keeps only the columns its readers use: s and the tip
# (sigma-match's `column`, the envelopes and the spectra).
HISTORY_COLUMNS = columns='s tip'
data/%-numerical.dat: params/%.par $(BIN)/galerkin-integrate
	@mkdir -p $(@D)
	$(LAUNCH) $(BIN)/galerkin-integrate -q -o $@ $< $(HISTORY_COLUMNS)

data/%-match.dat: params/%.par data/%-numerical.dat $(BIN)/galerkin-integrate $(BIN)/sigma-match
	$(call with_temporaries,$(call certified_match,$<,$(HISTORY_COLUMNS),data/$*-numerical.dat))

# What the figures draw of a history is its envelope (solvers/envelope.c):
# least and greatest sample in each of 1000 time bins, about one a pixel
# column of a figure's panel, which keeps every extremum and draws what the
# dense line draws there.  The perturbation histories are kept only as
# envelopes.
data/%-numerical-envelope.dat: params/%.par data/%-numerical.dat $(BIN)/envelope
	$(BIN)/envelope -q -o $@ $< in=data/$*-numerical.dat columns='s tip'

# $(call perturbation_envelope,ARGS,COLUMNS): the perturbation history of
# the case at its matched sigma, with ARGS, kept as the envelope of COLUMNS.
perturbation_envelope = $(call with_temporaries,$(BIN)/perturb-elliptic -q -o $@.tmp.history $< \
	sigma=$(call lookup,sigma,data/$*-match.dat) $1 && \
	$(BIN)/envelope -q -o $@ $< in=$@.tmp.history columns='$2')
data/%-perturbation-envelope.dat: params/%.par data/%-match.dat $(BIN)/perturb-elliptic $(BIN)/envelope tests/lookup.awk
	$(call perturbation_envelope,,s1 tip phi1 phi2)
data/%-eq41-envelope.dat: params/%.par data/%-match.dat $(BIN)/perturb-elliptic $(BIN)/envelope tests/lookup.awk
	$(call perturbation_envelope,phases=eq41,phi1 phi2)

# Spectrogram and power spectrum of the mass (column s) and of the tip.
data/%-spectrogram-mass.dat: params/%.par data/%-numerical.dat $(BIN)/stft
	$(BIN)/stft -q -o $@ $< in=data/$*-numerical.dat column=s mode=spectrogram detrend=mean
data/%-spectrogram-tip.dat: params/%.par data/%-numerical.dat $(BIN)/stft
	$(BIN)/stft -q -o $@ $< in=data/$*-numerical.dat column=tip mode=spectrogram
# The power spectra average segments of PSD_SEGMENT points, not the
# spectrogram's: a resolution of about 0.01 omega_1 resolves the lines.
PSD_SEGMENT = 8192
data/%-psd-mass.dat: params/%.par data/%-numerical.dat $(BIN)/stft
	$(BIN)/stft -q -o $@ $< in=data/$*-numerical.dat column=s mode=psd detrend=mean segment=$(PSD_SEGMENT)
data/%-psd-tip.dat: params/%.par data/%-numerical.dat $(BIN)/stft
	$(BIN)/stft -q -o $@ $< in=data/$*-numerical.dat column=tip mode=psd segment=$(PSD_SEGMENT)

case_data = $(foreach k,numerical numerical-envelope match perturbation-envelope \
              spectrogram-mass spectrogram-tip psd-mass psd-tip,data/$1-$k.dat)
# The eq. (41) phases only where a figure draws them (Figures 2-5).
PHASE_CASES = fig02-03 fig04-05
histories: $(foreach c,$(CASES),$(call case_data,$c)) \
           $(foreach c,$(PHASE_CASES),data/$c-eq41-envelope.dat)

# Candidate readings of each matched sigma (the report): the case's run
# with other models, over 5.5 of its measured beat periods, certified like
# the case; only the match is kept, not the history.  The run the figures
# use is the reading its parameter file names, and not repeated.
READINGS = nm1 nm-1 nm-2 nm-4 nm-8 lagrangian-1 lagrangian-2 lagrangian-4 lagrangian-8 \
           arclength-1 arclength-2 arclength-4 arclength-8
native = $(if $(filter nm1,$(shell sed -n 's/^model *= *//p' params/$1.par)),nm1,nm-4)
readings_of = $(filter-out $(call native,$1),$(READINGS))
reading_args = model=$(word 1,$(subst -, ,$1)) $(if $(word 2,$(subst -, ,$1)),modes=$(word 2,$(subst -, ,$1)))
# A reading's beat may be longer than the case's: Figures 14-15 with the
# energy-conserving model at N = 8 beat at about 1.6 times NM4's period.
READING_PERIODS_fig14-15 = 9
reading_span = t_end=$$$$(awk '$$$$2 == "result" && $$$$3 == "tau_measured" { print $(or $(READING_PERIODS_$1),5.5) * $$$$5 }' data/$1-match.dat)
define reading_rule
data/$1-reading-$2-match.dat: params/$1.par data/$1-match.dat $$(BIN)/galerkin-integrate $$(BIN)/sigma-match
	$$(call with_temporaries,$$(LAUNCH) $$(BIN)/galerkin-integrate -q -o $$@.tmp.run $$< $(call reading_args,$2) $(call reading_span,$1) $$(HISTORY_COLUMNS) && \
	$$(call certified_match,$$<,$(call reading_args,$2) $(call reading_span,$1) $$(HISTORY_COLUMNS),$$@.tmp.run))
endef
$(foreach c,$(CASES),$(foreach r,$(call readings_of,$c),$(eval $(call reading_rule,$c,$r))))
READING_DATA = $(foreach c,$(CASES),$(foreach r,$(call readings_of,$c),data/$c-reading-$r-match.dat))
readings: $(READING_DATA)

# ---------------------------------------------------------------- atlas ---
# The numerical atlas of the parametric study (report/atlas.md): NM1 (and
# in the full atlas the 4-mode models) beside PM1 at grid points of the
# four sweep families of Figures 10-13.  ATLAS names the grid: quick
# (params/atlas-quick.par), default (params/atlas.par), full
# (params/atlas-full.par), or a parameter file of one's own.
ATLAS = default
ATLAS_PAR = $(or $(wildcard $(ATLAS)),$(if $(filter default,$(ATLAS)),params/atlas.par,params/atlas-$(ATLAS).par))
ATLAS_NAME = $(if $(filter params/atlas.par,$(ATLAS_PAR)),default,$(patsubst atlas-%,%,$(basename $(notdir $(ATLAS_PAR)))))
ATLAS_DIR = data/atlas/$(ATLAS_NAME)
ATLAS_FIGURES = figures/atlas/$(ATLAS_NAME)
ATLAS_REPORT = report/atlas$(if $(filter default,$(ATLAS_NAME)),,-$(ATLAS_NAME))
ATLAS_FAMILY_FILES = $(shell sed -n 's/^families *= *//p' $(ATLAS_PAR) 2>/dev/null | tr ',' ' ')
atlas_make = $(MAKE) --no-print-directory ATLAS=$(ATLAS)

# atlas-plan expands the grid into one parameter file a point, a PM1
# curve file a family and the include points.mk, which lists the points
# (ATLAS_POINTS); make reads it, after making it, only in the steps below
# that need it.
$(ATLAS_DIR)/plan.dat $(ATLAS_DIR)/points.mk &: $(ATLAS_PAR) $(ATLAS_FAMILY_FILES) $(BIN)/atlas-plan
	$(LAUNCH) $(BIN)/atlas-plan -q -o $(ATLAS_DIR)/plan.dat $(ATLAS_PAR)
ifneq ($(filter atlas-points atlas-tables,$(MAKECMDGOALS)),)
include $(ATLAS_DIR)/points.mk
endif
# k of n: the points this run has computed so far, as each one finishes,
# of the ATLAS_TODO that make atlas found out of date.
atlas_done = $$(find $(ATLAS_DIR)/points -name '*.dat' -newer $(ATLAS_DIR)/started.stamp | wc -l)

# A point: its run, the certificate's two runs (as for the cases' matches)
# and the comparison with PM1; then one progress line.  atlas-point reads
# the tip's beats and the amplitudes of s and alpha1.
ATLAS_COLUMNS = columns='s alpha1 tip'
$(ATLAS_DIR)/points/%.dat: $(ATLAS_DIR)/points/%.par $(BIN)/galerkin-integrate $(BIN)/atlas-point
	@$(call with_temporaries,$(LAUNCH) $(BIN)/galerkin-integrate -q -o $@.tmp.run $< $(ATLAS_COLUMNS) && \
	$(call certificate_runs,$<,$(ATLAS_COLUMNS)) && \
	$(LAUNCH) $(BIN)/atlas-point -q -o $@ $< in=$@.tmp.run certify=$@.tmp.tight$(comma)$@.tmp.second)
	@echo "atlas $(ATLAS_NAME): $(atlas_done) of $(ATLAS_TODO), $*:" \
	    $$(awk -f report/atlas-progress.awk $@)

$(ATLAS_DIR)/curves/%.dat: $(ATLAS_DIR)/curves/%.par $(BIN)/perturb-elliptic
	$(LAUNCH) $(BIN)/perturb-elliptic -q -o $@ $<
# The collector depends on the points that exist: the missing ones are
# its rows with computed = 0, never a reason to stop.
.SECONDEXPANSION:
$(ATLAS_DIR)/%.dat: $(ATLAS_PAR) $(ATLAS_DIR)/plan.dat $(BIN)/atlas-collect \
                    $$(wildcard $(ATLAS_DIR)/points/%/*/*.dat)
	$(LAUNCH) $(BIN)/atlas-collect -q -o $@ $(ATLAS_PAR) family=$*

# Each family's figure (PM1 curves, the numerical points, their relative
# difference and PM1's validity map) and the atlas report.
atlas_plot = @mkdir -p $(@D); \
	$(GNUPLOT) -e "terminal='$1'; output='$@'; table='$(ATLAS_DIR)/$*.dat'; curves='$(ATLAS_DIR)/curves/$*.dat'" figures/atlas.gp
$(ATLAS_FIGURES)/%.png: figures/atlas.gp figures/style.gp $(ATLAS_DIR)/%.dat $(ATLAS_DIR)/curves/%.dat
	$(call atlas_plot,png)
$(ATLAS_FIGURES)/%.pdf: figures/atlas.gp figures/style.gp $(ATLAS_DIR)/%.dat $(ATLAS_DIR)/curves/%.dat
	$(call atlas_plot,pdf)
	sh figures/pin-pdf-date.sh $@
# The report's fixed text: its method, and what the default atlas shows.
ATLAS_TEXTS = report/atlas-notes.md report/atlas-findings.md
$(ATLAS_REPORT).md: report/make-atlas-report.sh report/lookup.sh tests/lookup.awk $(ATLAS_TEXTS) $(ATLAS_DIR)/plan.dat \
                    $(foreach f,$(ATLAS_FAMILY_NAMES),$(ATLAS_DIR)/$f.dat $(ATLAS_FIGURES)/$f.png $(ATLAS_FIGURES)/$f.pdf)
	sh report/make-atlas-report.sh $(ATLAS_PAR) $(ATLAS_DIR) $(ATLAS_FIGURES) > $@
$(ATLAS_REPORT).html: $(ATLAS_REPORT).md report/report.css
	$(call html_page,Numerical atlas)

atlas-points: $(addsuffix .dat,$(ATLAS_POINTS))
atlas-tables: $(ATLAS_REPORT).md $(ATLAS_REPORT).html

# make atlas: the plan and its cost first, then every point that is out
# of date (counted by a dry run; -k: a failed point loses nothing else),
# the tables, figures and report whatever failed, and a closing summary.
# Points newer than the start stamp were computed by this run; the others
# were up to date.
atlas:
	+@$(atlas_make) $(ATLAS_DIR)/plan.dat
	@awk '$$2 == "result" && $$3 == "points" { n = $$5 } $$2 == "result" && $$3 == "cost_core_seconds" { c = $$5 } \
	    END { printf "atlas $(ATLAS_NAME): %d points, estimated %.0f core-seconds (%.0f s on %d cores)\n", n, c, c / $(ATLAS_CORES), $(ATLAS_CORES) }' \
	    $(ATLAS_DIR)/plan.dat
	@touch $(ATLAS_DIR)/started.stamp
	+@todo=$$($(atlas_make) -n atlas-points | grep -c '/atlas-point -q -o '); \
	echo "atlas $(ATLAS_NAME): $$todo points to compute"; \
	$(atlas_make) -k atlas-points ATLAS_TODO=$$todo; status=$$?; \
	$(atlas_make) atlas-tables || status=1; \
	points=$$(sed -n 's/^ATLAS_POINTS += \(.*\)/\1.dat/p' $(ATLAS_DIR)/points.mk); \
	n=$$(echo "$$points" | wc -l); done=$$(echo "$$points" | xargs ls 2>/dev/null | wc -l); \
	new=$$(find $(ATLAS_DIR)/points -name '*.dat' -newer $(ATLAS_DIR)/started.stamp | wc -l); \
	echo "atlas $(ATLAS_NAME): $$n points: $$new computed, $$((n - done)) failed, $$((done - new)) skipped as up to date; report $(ATLAS_REPORT).html"; \
	exit $$status
atlas-quick:
	+@$(MAKE) --no-print-directory atlas ATLAS=quick
ATLAS_CORES = $(shell nproc 2>/dev/null || echo 1)

# --------------------------------------------------------------- tables ---
TABLE3_DATA = data/table3-se0.9.dat data/table3-se0.5.dat
report/table3.md: report/table3.sh report/lookup.sh tests/published.tsv tests/lookup.awk \
                  $(TABLE3_DATA)
	sh report/table3.sh $(TABLE3_DATA) > $@

table3: report/table3.md

report/table1.md: report/table1.sh
	sh report/table1.sh > $@
table1: report/table1.md

report/table2.md: report/cases-table.sh report/lookup.sh tests/published.tsv tests/lookup.awk \
                  $(call case_data,fig02-03) $(call case_data,fig04-05)
	sh report/cases-table.sh 2 "Comparison between perturbation and numerical solutions: parameter set 1" fig02-03 fig04-05 > $@
report/table4.md: report/cases-table.sh report/lookup.sh tests/published.tsv tests/lookup.awk \
                  $(call case_data,fig14-15) $(call case_data,fig16-17)
	sh report/cases-table.sh 4 "Comparison between perturbation and numerical solutions: parameter set 2" fig14-15 fig16-17 > $@
report/report.md: report/make-report.sh report/lookup.sh report/figures.tsv tests/published.tsv \
                  tests/check-published.sh tests/lookup.awk \
                  report/table1.md report/table2.md report/table3.md report/table4.md \
                  $(foreach f,$(FIGURES),figures/$f.png) $(READING_DATA)
	sh report/make-report.sh > $@
report/report.html: report/report.md report/report.css
	$(call html_page,Reproduction report)
report: report/report.md report/report.html

table2: report/table2.md
table4: report/table4.md

# -------------------------------------------------------------- figures ---
# Every figure is drawn twice by the same script, once per terminal; the
# PDF's creation date is pinned so that reruns are byte-identical.
GNUPLOT = SOURCE_DATE_EPOCH=0 gnuplot
figures/%.pdf: figures/%.gp figures/style.gp
	$(GNUPLOT) -e "terminal='pdf'; output='$@'" $<
	sh figures/pin-pdf-date.sh $@

figures/%.png: figures/%.gp figures/style.gp
	$(GNUPLOT) -e "terminal='png'; output='$@'" $<

$(FIGURES): %: figures/%.pdf figures/%.png
# What each figure plots: report/figures.tsv, read here for the
# dependencies and by the report for the provenance.
figure_inputs = $(shell awk -F '\t' -v f=$1 '$$1 == f { print $$2 }' report/figures.tsv)
$(foreach f,$(FIGURES),$(eval figures/$f.pdf figures/$f.png: $(call figure_inputs,$f) report/figures.tsv))
$(foreach f,fig02 fig03 fig04 fig05 fig14 fig15 fig16 fig17,$(eval figures/$f.pdf figures/$f.png: figures/response.gp))
figures: $(FIGURES) table1 table2 table3 table4

# ---------------------------------------------------------------- tests ---
# Every output that tests/published.tsv compares against, and every
# certified match.
PUBLISHED_DATA = $(sort $(shell awk -F '\t' 'NR > 1 { print $$8 }' tests/published.tsv))
CERTIFIED_DATA = $(foreach c,$(CASES),data/$c-match.dat) $(READING_DATA)
# One build's whole suite: unit, program, bad-input and robustness tests,
# and in the release build the published values and the certificates of
# the pipeline's outputs.  The sanitizer build tests its own programs and
# never touches data/: the pipeline is the release build's.
ifeq ($(SANITIZE),1)
check-suite: all $(addprefix $(BUILD)/tests/,$(C_TESTS))
	BIN=$(BIN) TESTBIN=$(BUILD)/tests sh tests/run.sh $(C_TESTS) $(SH_TESTS)
else
check-suite: all $(addprefix $(BUILD)/tests/,$(C_TESTS)) $(PUBLISHED_DATA) $(CERTIFIED_DATA) \
             report/report.html
	BIN=$(BIN) TESTBIN=$(BUILD)/tests CERTIFIED='$(CERTIFIED_DATA)' \
	    sh tests/run.sh $(C_TESTS) $(SH_TESTS) $(PIPELINE_TESTS)
endif

check-fuzz: $(addprefix build/fuzz/,$(FUZZERS))
	FUZZ_SECONDS=$(FUZZ_SHORT) FUZZERS="$(FUZZERS)" sh tests/run.sh fuzz

# make check: the suite, the suite again under ASan and UBSan, and a short
# fuzz run, closing with one "N passed, N failed" line for all of them.
# make check SANITIZE=1: the sanitizer suite alone.
FUZZ_SHORT = 15
ifeq ($(SANITIZE),1)
check: check-suite
else
# The pipeline's outputs are the release suite's prerequisites; after it,
# nothing of make check may touch them (tests/outputs-unchanged.sh).
check:
	@mkdir -p build && rm -f build/check-counts
	@$(MAKE) --no-print-directory check-suite COUNTS=$(CURDIR)/build/check-counts
	@sh tests/outputs-unchanged.sh snapshot build/outputs.before
	@$(MAKE) --no-print-directory check-suite SANITIZE=1 COUNTS=$(CURDIR)/build/check-counts
	@$(MAKE) --no-print-directory check-fuzz COUNTS=$(CURDIR)/build/check-counts
	@sh tests/outputs-unchanged.sh compare build/outputs.before >> build/check-counts
	@awk '{ p += $$1; f += $$2 } END { print "total: " p " passed, " f " failed"; exit f > 0 }' build/check-counts
endif

# ---------------------------------------------------------------- bench ---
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
run_benches = status=0; for b in $1; do $$b || status=1; done
bench-quick: $(BENCH_BIN)
	@$(call run_benches,$(BUILD)/tests/bench-perturb "$(BUILD)/tests/bench-galerkin quick"); exit $$status
bench: $(BENCH_BIN)
	@mkdir -p build/bench
	@$(call run_benches,$(BUILD)/tests/bench-perturb "$(BUILD)/tests/bench-galerkin -o build/bench/work-precision.dat"); \
	    $(GNUPLOT) -e "terminal='png'; output='build/bench/work-precision.png'" figures/work-precision.gp \
	    && echo "bench: work-precision figure in build/bench/work-precision.png" || status=1; exit $$status
bench-pipeline:
	sh tests/bench-pipeline.sh

# ----------------------------------------------------------------- fuzz ---
# libFuzzer (clang) with ASan and UBSan on the two parsers that read user
# files.  `make fuzz` runs each for FUZZ_SECONDS; inputs that ever crashed
# go into tests/fuzz/regressions and are replayed by `make check`
# (tests/fuzz.sh).
FUZZ_SECONDS = 120
FUZZ_CORE = $(filter-out solvers/core/version.c,$(wildcard solvers/core/*.c))
build/fuzz/%: tests/fuzz/%.c $(FUZZ_CORE) $(wildcard solvers/core/*.h)
	@mkdir -p $(@D)
	clang -std=c11 -D_XOPEN_SOURCE=700 -g -O1 -Isolvers \
	    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
	    -o $@ $< $(FUZZ_CORE) solvers/core/version.c $(LDLIBS_CORE)

fuzz: $(addprefix build/fuzz/,$(FUZZERS))
	sh tests/fuzz.sh $(FUZZ_SECONDS) $(FUZZERS)

# ----------------------------------------------------------------- deps ---
DEBIAN_PACKAGES = build-essential libsundials-dev libfftw3-dev libgsl-dev \
                  liblapacke-dev gnuplot-nox fonts-dejavu-core pandoc \
                  python3-scipy clang libclang-rt-14-dev valgrind chromium \
                  $(SLURM_PACKAGES)
SLURM_PACKAGES = slurm-wlm munge
# $(call install_missing,PACKAGES): apt-get installs those not installed.
install_missing = missing=$$(for p in $1; do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | \
	    grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	    sudo=; [ "$$(id -u)" = 0 ] || sudo=sudo; \
	    echo "installing:" $$missing; \
	    $$sudo apt-get update -q && \
	    DEBIAN_FRONTEND=noninteractive $$sudo apt-get install -y -q $$missing; \
	fi
deps:
	@$(call install_missing,$(DEBIAN_PACKAGES))

# make check-slurm: the quick atlas on a real single-node Slurm started
# here (tests/check-slurm.sh): -j1, -j2 and Slurm outputs byte-identical,
# and a job cancelled with scancel costs exactly its point on a rerun.
check-slurm: all
	@$(call install_missing,$(SLURM_PACKAGES))
	@sh tests/check-slurm.sh

clean:
	rm -rf build bin data/*.dat data/*.tmp.* data/atlas figures/atlas figures/*.pdf figures/*.png report/table*.md \
	    report/report.md report/report.html report/atlas*.html \
	    $(filter-out $(ATLAS_TEXTS),$(wildcard report/atlas*.md))


.PHONY: atlas atlas-quick atlas-points atlas-tables check-slurm all bench bench-quick bench-pipeline check check-suite check-fuzz deps fuzz clean figures histories readings report table1 table2 table3 table4 $(FIGURES)
