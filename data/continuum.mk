# The continuum limit (issue 22): each case's beat period and matched sigma
# against the number of modes N, for eqs. (3)-(4) and their two
# energy-conserving completions, every run certified as the readings are
# (data/readings.mk).  N up to 8 are the readings' matches (or the case's
# own, for its native model); larger N are runs of their own, here.
# make continuum builds the tables (data/continuum/CASE-MODEL.dat) and
# their figures; make figures and report do not.
# CONTINUUM_MODES_CASE, where set, is that case's own list: Figures 14-15,
# whose verdict rests on four modes and whose limits are in range at
# N = 16, go on to N = 32, the check of the extrapolation from N <= 16.
CONTINUUM_MODELS = nm lagrangian arclength
CONTINUUM_MODES = 1 2 4 8 16
CONTINUUM_MODES_fig14-15 = 1 2 4 8 16 32
READING_MODES = 1 2 4 8
continuum_modes = $(or $(CONTINUUM_MODES_$1),$(CONTINUUM_MODES))
continuum_extra = $(filter-out $(READING_MODES),$(call continuum_modes,$1))
# $(call continuum_match,CASE,MODEL,N): the match of that run.
continuum_match = $(if $(filter $(call native,$1),$2-$3),data/$1-match.dat,$(if \
    $(filter $3,$(READING_MODES)),data/$1-reading-$2-$3-match.dat,data/continuum/$1-$2-$3-match.dat))
$(foreach c,$(CASES),$(foreach m,$(CONTINUUM_MODELS),$(foreach n,$(call continuum_extra,$c),$(eval \
    $(call reading_rules,$c,$m-$n,data/continuum/runs/$c-$m-$n,data/continuum/$c-$m-$n-match.dat)))))

# The second discretisation (issue 22, item 3): each model with the static
# correction (galerkin-integrate correction=static), for the cases
# CONTINUUM_STATIC_CASES at the mode counts CONTINUUM_STATIC_MODES: the
# two beam-started cases, whose modes have limits to check it against.
# Not the mass-started ones: the correction's curvature has a corner at
# s_e, which their mass crosses on every swing, and there the certificate's
# tight runs cost up to thirty times the first (Figures 4-5, N = 4).
CONTINUUM_STATIC_CASES = fig14-15 fig02-03
CONTINUUM_STATIC_MODES = 1 2 4 8 16
static_modes = $(if $(filter $1,$(CONTINUUM_STATIC_CASES)),$(CONTINUUM_STATIC_MODES))
static_match = data/continuum/$1-$2-$3-static-match.dat
$(foreach c,$(CASES),$(foreach m,$(CONTINUUM_MODELS),$(foreach n,$(call static_modes,$c),$(eval \
    $(call reading_rules,$c,$m-$n-static,data/continuum/runs/$c-$m-$n-static,$(call static_match,$c,$m,$n))))))

# $(call continuum_table,CASE,MODEL,VARIANT): the table of one case and
# model, data/continuum/CASE-MODEL.dat, or with VARIANT static the
# corrected runs' data/continuum/CASE-MODEL-static.dat; it also says
# whether the paper's mode count (NM4) is within CONTINUUM_NEAR of the
# limit.  continuum_modes and continuum_match, or static_modes and
# static_match, name its rows.
CONTINUUM_PAPER_MODES = 4
CONTINUUM_NEAR = 0.01
SETTINGS += CONTINUUM_PAPER_MODES CONTINUUM_NEAR
define continuum_table
data/continuum/$1-$2$(if $3,-$3).dat: data/continuum.sh $(BIN)/datum \
        $(foreach n,$(call $(or $3,continuum)_modes,$1),$(call $(or $3,continuum)_match,$1,$2,$n)) \
        $(call setting,CONTINUUM_PAPER_MODES) $(call setting,CONTINUUM_NEAR)
	$$(call markdown,data/continuum.sh $1 $2$(if $3,-$3) $(CONTINUUM_PAPER_MODES) $(CONTINUUM_NEAR) \
	    $(foreach n,$(call $(or $3,continuum)_modes,$1),$n=$(call $(or $3,continuum)_match,$1,$2,$n)))
endef
$(foreach c,$(CASES),$(foreach m,$(CONTINUUM_MODELS),$(eval $(call continuum_table,$c,$m))))
$(foreach c,$(CONTINUUM_STATIC_CASES),$(foreach m,$(CONTINUUM_MODELS),$(eval $(call continuum_table,$c,$m,static))))
CONTINUUM_DATA = $(foreach c,$(CASES),$(foreach m,$(CONTINUUM_MODELS),data/continuum/$c-$m.dat)) \
    $(foreach c,$(CONTINUUM_STATIC_CASES),$(foreach m,$(CONTINUUM_MODELS),data/continuum/$c-$m-static.dat))

continuum_plot = $(call step,PLOT,sh figures/plot.sh $1 $@ figures/continuum.gp case=$*)
# A case's figure draws its corrected series where it has one.
continuum_figure_data = figures/continuum.gp figures/style.gp tests/published.tsv $(BIN)/datum \
    $(foreach m,$(CONTINUUM_MODELS),data/continuum/$1-$m.dat $(if $(call static_modes,$1),data/continuum/$1-$m-static.dat))
$(foreach c,$(CASES),$(foreach t,png pdf,$(eval figures/continuum/$c.$t: $(call continuum_figure_data,$c))))
figures/continuum/%.png:
	$(call continuum_plot,png)
figures/continuum/%.pdf:
	$(call continuum_plot,pdf)

# The cost first (data/continuum-cost.awk), from the last build's times.
continuum:
	@awk -v plan='$(foreach c,$(CASES),$c:$(subst $() ,$(comma),$(call continuum_extra,$c)))' \
	    -v corrected='$(foreach c,$(CONTINUUM_STATIC_CASES),$c:$(subst $() ,$(comma),$(call static_modes,$c)))' \
	    -v cores=$(ATLAS_CORES) \
	    -f data/continuum-cost.awk build/steps.log 2>/dev/null || :
	+@$(MAKE) --no-print-directory continuum-tables
continuum-tables: $(CONTINUUM_DATA) $(foreach c,$(CASES),figures/continuum/$c.png figures/continuum/$c.pdf)

.PHONY: continuum continuum-tables
