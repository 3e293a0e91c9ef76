# Each case's matched sigma, and its candidate readings (the report): the
# case's run with other models, over READING_PERIODS of its measured beat
# periods (or its file's reading_periods), certified like the case.  The
# match is kept; its three runs, in data/runs/, are not.  The run the
# figures use is the reading its parameter file names, and not repeated.
READINGS = nm1 nm-1 nm-2 nm-4 nm-8 lagrangian-1 lagrangian-2 lagrangian-4 lagrangian-8 \
           arclength-1 arclength-2 arclength-4 arclength-8
SETTINGS += READINGS
TYPE.READINGS = readings
readings_of = $(filter-out $(call native,$1),$(READINGS))
# READING: MODEL, MODEL-N, or MODEL-N-static (the continuum study's runs
# with the static correction).
reading_args = model=$(word 1,$(subst -, ,$1)) $(if $(word 2,$(subst -, ,$1)),modes=$(word 2,$(subst -, ,$1))) \
    $(if $(word 3,$(subst -, ,$1)),correction=$(word 3,$(subst -, ,$1)))
READING_PERIODS = 5.5
SETTINGS += READING_PERIODS
TYPE.READING_PERIODS = number
reading_periods = $(or $(call case_fact,$1,reading_periods),$(READING_PERIODS))
# What a reading's span depends on: the case's match, and the default
# span where the case's file gives none.
reading_span_inputs = data/$1-match.dat $(BIN)/datum $(if $(call case_fact,$1,reading_periods),,$(call setting,READING_PERIODS))
# $(call reading_span,CASE): t_end, that many of the case's beat periods
# (its match's tau_measured).
reading_span = t_end=$$(awk -v k=$(call reading_periods,$1) -v tau=$$($(BIN)/datum data/$1-match.dat '\#tau_measured') \
    'BEGIN { print k * tau }')

# A measurement's stem: CASE (the case's own run, data/CASE-numerical.dat)
# or CASE-reading-READING (a run of its own, data/runs/STEM.dat); case
# names never hold "-reading-" (data/registry.awk).  Its certificate's
# runs are data/runs/STEM-tight.dat and STEM-second.dat.
stem_case = $(firstword $(subst -reading-, ,$1))
stem_reading = $(if $(findstring -reading-,$1),$(lastword $(subst -reading-, ,$1)))
stem_run = $(if $(call stem_reading,$1),data/runs/$1.dat,data/$1-numerical.dat)
stem_args = $(if $(call stem_reading,$1),$(call reading_args,$(call stem_reading,$1)) $(call reading_span,$(call stem_case,$1)))
stem_inputs = $(call case_par,$(call stem_case,$1)) \
    $(if $(call stem_reading,$1),$(call reading_span_inputs,$(call stem_case,$1)))

# The runs, and their match.  A reading's runs are removed once its match
# is made, but they are secondary, not intermediate: make -j starts the
# runs of many matches before it makes the first match, and an
# interrupted make would delete every intermediate run it had made.
# Every run waits for its case's check (data/cases.mk).
RUN_INPUTS = $(BIN)/galerkin-integrate $(call setting,RUN_COLUMNS)
checked = | data/$$(call stem_case,$$*)-case.dat
data/runs/%-tight.dat: $$(call stem_inputs,$$*) $(RUN_INPUTS) $(CERTIFICATE) $(checked)
	$(call integrate,$<,$(call stem_args,$*) columns='$(RUN_COLUMNS)' $(CERTIFICATE_TIGHT))
data/runs/%-second.dat: $$(call stem_inputs,$$*) $(RUN_INPUTS) $(CERTIFICATE) $(checked)
	$(call integrate,$<,$(call stem_args,$*) columns='$(RUN_COLUMNS)' $(CERTIFICATE_SECOND))
data/runs/%.dat: $$(if $$(call stem_reading,$$*),$$(call stem_inputs,$$*),no-such-reading/$$*) $(RUN_INPUTS) $(checked)
	$(call integrate,$<,$(call stem_args,$*) columns='$(RUN_COLUMNS)')
data/%-match.dat: $$(call stem_inputs,$$*) $$(call stem_run,$$*) data/runs/%-tight.dat data/runs/%-second.dat \
                  $(BIN)/sigma-match $(CERTIFIED_TOOLS)
	$(call match,$(call stem_run,$*),data/runs/$*-tight.dat,data/runs/$*-second.dat,$(call stem_args,$*) columns='$(RUN_COLUMNS)')
	$(if $(call stem_reading,$*),@rm -f data/runs/$*.dat data/runs/$*-tight.dat data/runs/$*-second.dat)
reading_stems = $(foreach c,$(CASES),$(foreach r,$(call readings_of,$c),$c-reading-$r))
READING_DATA = $(foreach s,$(reading_stems),data/$s-match.dat)
.SECONDARY: $(foreach s,$(reading_stems),data/runs/$s.dat data/runs/$s-tight.dat data/runs/$s-second.dat)
readings: $(READING_DATA)
