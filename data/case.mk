# make case CASE=NAME|FILE (data/cases.mk reads CASE): the whole analysis
# of one case, as the paper's cases get it, ending with its page;
# READINGS=... (given on the command line) adds those candidate readings,
# CONTINUUM=1 its continuum study.  Included after the readings and the
# continuum study, whose lists its goals name as make reads them.
ifneq ($(filter-out 1,$(CONTINUUM)),)
$(error CONTINUUM '$(CONTINUUM)': 1 adds the case's continuum study to make case, nothing else does)
endif
case_pngs = $(filter %.png,$(call case_figures,$1))
case_readings = $(if $(filter command line,$(origin READINGS)),$(foreach r,$(call readings_of,$1),data/$1-reading-$r-match.dat))
case_continuum = $(if $(filter 1,$(CONTINUUM)),$(foreach m,$(CONTINUUM_MODELS),data/continuum/$1-$m.dat \
    $(if $(call static_modes,$1),data/continuum/$1-$m-static.dat)) figures/continuum/$1.png figures/continuum/$1.pdf)
# The page's decisions (solvers/report-facts.c), on the claims that any
# case's analysis makes (report/case-claims.tsv).
data/%-facts.dat: report/case-claims.tsv tests/published.tsv $(BIN)/report-facts $$(call case_data,$$*)
	$(call step,FACTS,$(BIN)/report-facts -q -o $@ claims=report/case-claims.tsv published=tests/published.tsv \
	    cases=case=$* count_published=no)
report/cases/%.md: export CASE_DATA = $(call case_data,$*)
report/cases/%.md: report/case-page.sh report/case-rows.sh report/lookup.sh $(BIN)/datum tests/published.tsv \
                   $$(call case_data,$$*) data/%-facts.dat $$(call case_figures,$$*) figures/cases/%-matching.png figures/cases/%-matching.pdf
	$(call markdown,report/case-page.sh $* $(call case_pngs,$*) figures/cases/$*-matching.png)
# The Markdown is kept beside its page, as the report's is.
.PRECIOUS: report/cases/%.md
report/cases/%.html: report/cases/%.md $(HTML_PAGE)
	$(call html_page,Case $*,../report.css)
ifneq ($(filter case,$(MAKECMDGOALS)),)
ifeq ($(CASE_NAME),)
$(error make case: which case? CASE=NAME (one of: $(CASES)) or CASE=FILE)
endif
endif
CASE_GOALS = $(call case_data,$(CASE_NAME)) $(call case_figures,$(CASE_NAME)) $(call case_readings,$(CASE_NAME)) \
    figures/cases/$(CASE_NAME)-matching.png figures/cases/$(CASE_NAME)-matching.pdf \
    $(call case_continuum,$(CASE_NAME)) report/cases/$(CASE_NAME).md report/cases/$(CASE_NAME).html
# The cost first (data/case-cost.awk), from the last build's times.
case:
	@awk -v name='$(CASE_NAME)' -v par='$(CASE_FILE)' -v cores=$(CORES) \
	    -f data/case-cost.awk $(REGISTRY) $(CASE_FILE) $(wildcard build/steps.log)
	+@$(MAKE) --no-print-directory case-goals
	@echo "case $(CASE_NAME): report/cases/$(CASE_NAME).html"
case-goals: $(CASE_GOALS)
.PHONY: case case-goals
