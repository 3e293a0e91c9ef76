# Candidate readings of each matched sigma (the report): the case's run
# with other models, over READING_PERIODS of its measured beat periods,
# certified like the case.  The match is kept; its three runs, in
# data/runs/, are intermediate files.  The run the figures use is the
# reading its parameter file names, and not repeated.
READINGS = nm1 nm-1 nm-2 nm-4 nm-8 lagrangian-1 lagrangian-2 lagrangian-4 lagrangian-8 \
           arclength-1 arclength-2 arclength-4 arclength-8
# Each case's own model, as its parameter file names it: one process for
# every case, as the Makefile is read, not one a call.
CASE_MODELS := $(shell awk '/^model *=/ { sub(/^model *= */, ""); f = FILENAME; \
    sub(/^params\//, "", f); sub(/\.par$$/, "", f); print f ":" $$0 }' $(CASES:%=params/%.par))
native = $(if $(filter $1:nm1,$(CASE_MODELS)),nm1,nm-4)
readings_of = $(filter-out $(call native,$1),$(READINGS))
# READING: MODEL, MODEL-N, or MODEL-N-static (the continuum study's runs
# with the static correction).
reading_args = model=$(word 1,$(subst -, ,$1)) $(if $(word 2,$(subst -, ,$1)),modes=$(word 2,$(subst -, ,$1))) \
    $(if $(word 3,$(subst -, ,$1)),correction=$(word 3,$(subst -, ,$1)))
# A reading's beat may be longer than the case's: Figures 14-15 with the
# energy-conserving model at N = 8 beat at about 1.6 times NM4's period.
READING_PERIODS = 5.5
READING_PERIODS_fig14-15 = 9
SETTINGS += READING_PERIODS $(foreach c,$(CASES),READING_PERIODS_$c)
reading_periods = $(if $(READING_PERIODS_$1),READING_PERIODS_$1,READING_PERIODS)
# $(call reading_span,CASE): t_end, that many of the case's beat periods.
reading_span = t_end=$$$$(awk -v k=$($(call reading_periods,$1)) '$$$$3 == "tau_measured" { print k * $$$$5 }' data/$1-match.dat)

# $(call reading_rules,CASE,READING,RUNS,MATCH): the run of READING on
# CASE, its certificate's two runs (RUNS.dat, RUNS-tight.dat,
# RUNS-second.dat) and their match MATCH.  The runs are removed once
# their match is made, but they are secondary, not intermediate: make -j
# starts the runs of many matches before it makes the first match, and
# an interrupted make would delete every intermediate run it had made.
define reading_rules
$3.dat: params/$1.par data/$1-match.dat $$(BIN)/galerkin-integrate \
        $$(call setting,$(call reading_periods,$1)) $$(call setting,RUN_COLUMNS)
	$$(call integrate,$$<,$(call reading_args,$2) $(call reading_span,$1) columns='$$(RUN_COLUMNS)')
$3-tight.dat: params/$1.par data/$1-match.dat $$(BIN)/galerkin-integrate \
        $$(call setting,$(call reading_periods,$1)) $$(call setting,RUN_COLUMNS) $$(CERTIFICATE)
	$$(call integrate,$$<,$(call reading_args,$2) $(call reading_span,$1) columns='$$(RUN_COLUMNS)' $$(CERTIFICATE_TIGHT))
$3-second.dat: params/$1.par data/$1-match.dat $$(BIN)/galerkin-integrate \
        $$(call setting,$(call reading_periods,$1)) $$(call setting,RUN_COLUMNS) $$(CERTIFICATE)
	$$(call integrate,$$<,$(call reading_args,$2) $(call reading_span,$1) columns='$$(RUN_COLUMNS)' $$(CERTIFICATE_SECOND))
$4: params/$1.par $3.dat $3-tight.dat $3-second.dat $$(BIN)/sigma-match $$(CERTIFIED_TOOLS)
	$$(call match,$3.dat,$3-tight.dat,$3-second.dat,$(call reading_args,$2) $(call reading_span,$1) columns='$$(RUN_COLUMNS)')
	@rm -f $3.dat $3-tight.dat $3-second.dat
.SECONDARY: $3.dat $3-tight.dat $3-second.dat
endef
$(foreach c,$(CASES),$(foreach r,$(call readings_of,$c),\
    $(eval $(call reading_rules,$c,$r,data/runs/$c-reading-$r,data/$c-reading-$r-match.dat))))
READING_DATA = $(foreach c,$(CASES),$(foreach r,$(call readings_of,$c),data/$c-reading-$r-match.dat))
readings: $(READING_DATA)
