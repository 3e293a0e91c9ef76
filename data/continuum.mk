# The continuum limit (issue 22): each case's beat period and matched sigma
# against the number of modes N, for eqs. (3)-(4) and their two
# energy-conserving completions, every run certified as the readings are
# (data/readings.mk).  N up to 8 are the readings' matches (or the case's
# own, for its native model); larger N are runs of their own, here.
# make continuum builds the tables (data/continuum/CASE-MODEL.dat) and
# their figures; make figures and report do not.
# A case's file may give its own list (continuum_modes): Figures 14-15,
# whose verdict rests on four modes and whose limits are in range at
# N = 16, go on to N = 32, the check of the extrapolation from N <= 16.
CONTINUUM_MODELS = nm lagrangian arclength
SETTINGS += CONTINUUM_MODELS
TYPE.CONTINUUM_MODELS = words
CONTINUUM_MODES = 1 2 4 8 16
READING_MODES = 1 2 4 8
SETTINGS += CONTINUUM_MODES
TYPE.CONTINUUM_MODES = doubling
continuum_modes = $(or $(call case_fact,$1,continuum_modes),$(CONTINUUM_MODES))
continuum_extra = $(filter-out $(READING_MODES),$(call continuum_modes,$1))
# $(call continuum_match,CASE,MODEL,N): the match of that run.
continuum_match = $(if $(filter $(call native,$1),$2-$3),data/$1-match.dat,$(if \
    $(filter $3,$(READING_MODES)),data/$1-reading-$2-$3-match.dat,data/continuum/$1-$2-$3-match.dat))

# The second discretisation (issue 22, item 3): each model with the static
# correction (galerkin-integrate correction=static), for the cases whose
# files list mode counts for it (continuum_static): the two beam-started
# cases, whose modes have limits to check it against.  Not the
# mass-started ones: the correction's curvature has a corner at s_e,
# which their mass crosses on every swing, and there the certificate's
# tight runs cost up to thirty times the first (Figures 4-5, N = 4).
static_modes = $(call case_fact,$1,continuum_static)
CONTINUUM_STATIC_CASES = $(foreach c,$(CASES),$(if $(call static_modes,$c),$c))
static_match = data/continuum/$1-$2-$3-static-match.dat

# A continuum run's stem, CASE-MODEL-N or CASE-MODEL-N-static, read from
# its end (a case's name may hold '-'): its case and its reading.
empty :=
space := $(empty) $(empty)
but_last = $(wordlist 2,$(words $1),x $1)
stem_words = $(subst -, ,$1)
unstatic = $(if $(filter static,$(lastword $1)),$(call but_last,$1),$1)
continuum_case = $(subst $(space),-,$(call but_last,$(call but_last,$(call unstatic,$(call stem_words,$1)))))
continuum_reading = $(patsubst $(call continuum_case,$1)-%,%,$1)
continuum_args = $(call reading_args,$(call continuum_reading,$1)) $(call reading_span,$(call continuum_case,$1))
continuum_inputs = $(call case_par,$(call continuum_case,$1)) $(call reading_span_inputs,$(call continuum_case,$1))
data/continuum/runs/%-tight.dat: $$(call continuum_inputs,$$*) $(RUN_INPUTS) $(CERTIFICATE) | data/$$(call continuum_case,$$*)-case.dat
	$(call integrate,$<,$(call continuum_args,$*) columns='$(RUN_COLUMNS)' $(CERTIFICATE_TIGHT))
data/continuum/runs/%-second.dat: $$(call continuum_inputs,$$*) $(RUN_INPUTS) $(CERTIFICATE) | data/$$(call continuum_case,$$*)-case.dat
	$(call integrate,$<,$(call continuum_args,$*) columns='$(RUN_COLUMNS)' $(CERTIFICATE_SECOND))
data/continuum/runs/%.dat: $$(call continuum_inputs,$$*) $(RUN_INPUTS) | data/$$(call continuum_case,$$*)-case.dat
	$(call integrate,$<,$(call continuum_args,$*) columns='$(RUN_COLUMNS)')
data/continuum/%-match.dat: $$(call continuum_inputs,$$*) data/continuum/runs/%.dat data/continuum/runs/%-tight.dat \
                            data/continuum/runs/%-second.dat $(BIN)/sigma-match $(CERTIFIED_TOOLS)
	$(call match,data/continuum/runs/$*.dat,data/continuum/runs/$*-tight.dat,data/continuum/runs/$*-second.dat,$(call \
	    continuum_args,$*) columns='$(RUN_COLUMNS)')
	@rm -f data/continuum/runs/$*.dat data/continuum/runs/$*-tight.dat data/continuum/runs/$*-second.dat
continuum_stems = $(foreach c,$(CASES),$(foreach m,$(CONTINUUM_MODELS),$(foreach n,$(call continuum_extra,$c),$c-$m-$n) \
    $(foreach n,$(call static_modes,$c),$c-$m-$n-static)))
# The runs are removed once matched (the rule above) and never remade for
# their own sake; the certified matches, a few lines each, are kept: as
# intermediates make would delete them after make continuum, and a
# change to the tables' program would then rerun every run.
.SECONDARY: $(foreach s,$(continuum_stems),data/continuum/runs/$s.dat data/continuum/runs/$s-tight.dat \
    data/continuum/runs/$s-second.dat data/continuum/$s-match.dat)

# The table of one case and model, data/continuum/CASE-MODEL.dat, or of
# its corrected runs, data/continuum/CASE-MODEL-static.dat; it also says
# whether the paper's mode count (NM4) is within CONTINUUM_NEAR of the
# limit.  A table's stem is CASE-MODEL or CASE-MODEL-static.
CONTINUUM_PAPER_MODES = 4
CONTINUUM_NEAR = 0.01
SETTINGS += CONTINUUM_PAPER_MODES CONTINUUM_NEAR
TYPE.CONTINUUM_PAPER_MODES = count
TYPE.CONTINUUM_NEAR = number
table_static = $(filter static,$(lastword $(call stem_words,$1)))
table_case = $(subst $(space),-,$(call but_last,$(call unstatic,$(call stem_words,$1))))
table_model = $(lastword $(call unstatic,$(call stem_words,$1)))
# $(call table_rows,STEM): N=MATCH for each row of the table.
table_rows = $(if $(call table_static,$1),$(foreach n,$(call static_modes,$(call table_case,$1)),$n=$(call \
    static_match,$(call table_case,$1),$(call table_model,$1),$n)),$(foreach n,$(call continuum_modes,$(call \
    table_case,$1)),$n=$(call continuum_match,$(call table_case,$1),$(call table_model,$1),$n)))
# A table depends on the list of its rows: its case's file, or the default.
table_list = $(if $(call case_fact,$(call table_case,$1),continuum_modes),$(call case_par,$(call table_case,$1)),$(call \
    setting,CONTINUUM_MODES))
data/continuum/%.dat: $(BIN)/continuum-limit $$(foreach r,$$(call table_rows,$$*),$$(lastword $$(subst =, ,$$r))) \
                      $$(call table_list,$$*) $(call setting,CONTINUUM_PAPER_MODES) $(call setting,CONTINUUM_NEAR)
	$(call step,LIMIT,$(BIN)/continuum-limit -q -o $@ rows='$(call table_rows,$*)' \
	    paper_modes=$(CONTINUUM_PAPER_MODES) near=$(CONTINUUM_NEAR))
CONTINUUM_DATA = $(foreach c,$(CASES),$(foreach m,$(CONTINUUM_MODELS),data/continuum/$c-$m.dat)) \
    $(foreach c,$(CONTINUUM_STATIC_CASES),$(foreach m,$(CONTINUUM_MODELS),data/continuum/$c-$m-static.dat))

continuum_plot = $(call step,PLOT,sh figures/plot.sh $1 $@ figures/continuum.gp case=$* models='$(CONTINUUM_MODELS)' \
    with_static=$(if $(call static_modes,$*),1,0) has_published=$(if $(call case_fact,$*,published),1,0))
# A case's figure draws its corrected series where it has one.
continuum_figure_data = figures/continuum.gp figures/style.gp tests/published.tsv $(BIN)/datum $(call setting,CONTINUUM_MODELS) \
    $(foreach m,$(CONTINUUM_MODELS),data/continuum/$1-$m.dat $(if $(call static_modes,$1),data/continuum/$1-$m-static.dat))
figures/continuum/%.png: $$(call continuum_figure_data,$$*)
	$(call continuum_plot,png)
figures/continuum/%.pdf: $$(call continuum_figure_data,$$*)
	$(call continuum_plot,pdf)

# The cost first (data/continuum-cost.awk), from the last build's times.
continuum:
	@awk -v plan='$(foreach c,$(CASES),$c:$(subst $(space),$(comma),$(call continuum_extra,$c)))' \
	    -v corrected='$(foreach c,$(CONTINUUM_STATIC_CASES),$c:$(subst $(space),$(comma),$(call static_modes,$c)))' \
	    -v cores=$(ATLAS_CORES) \
	    -f data/continuum-cost.awk build/steps.log 2>/dev/null || :
	+@$(MAKE) --no-print-directory continuum-tables
continuum-tables: $(CONTINUUM_DATA) $(foreach c,$(CASES),figures/continuum/$c.png figures/continuum/$c.pdf)

.PHONY: continuum continuum-tables
