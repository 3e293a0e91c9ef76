# The tables and the report: Markdown generated from the data by the
# scripts here, and HTML by pandoc (markdown and html_page:
# solvers/build.mk).

TABLE3_DATA = data/table3-se0.9.dat data/table3-se0.5.dat
report/table3.md: report/table3.sh report/lookup.sh $(BIN)/datum tests/published.tsv \
                  report/text/table3.md $(TABLE3_DATA)
	$(call markdown,report/table3.sh $(TABLE3_DATA))
report/table1.md: report/table1.sh
	$(call markdown,report/table1.sh)
# The texts the table scripts fill, and what those texts read.
CASES_TABLE_TEXT = report/text/cases-table.md data/settings.dat
# Tables 2 and 4: the cases whose files name the table, in the
# registry's order.
CASES_TABLE_TITLE_2 = Comparison between perturbation and numerical solutions: parameter set 1
CASES_TABLE_TITLE_4 = Comparison between perturbation and numerical solutions: parameter set 2 (ours: Table 4 of the paper is lost)
report/table2.md report/table4.md: report/table%.md: report/report.mk report/cases-table.sh report/case-rows.sh report/lookup.sh $(BIN)/datum tests/published.tsv \
        $(CASES_TABLE_TEXT) $$(foreach c,$$(call cases_of_table,$$*),$$(call case_data,$$c))
	$(call markdown,report/cases-table.sh $* '$(CASES_TABLE_TITLE_$*)' $(call cases_of_table,$*))
table1: report/table1.md
table2: report/table2.md
table3: report/table3.md
table4: report/table4.md

# Every decision the report states (solvers/report-facts.c): the
# figures' claims of report/claims.tsv, each figure's outcome, the
# summary's counts.  The figures' cases, FIGURE=CASE, from the registry.
FIGURE_CASES = $(patsubst figure:%,%,$(filter figure:%,$(CASE_FACTS)))
# Every output that tests/published.tsv compares against.
PUBLISHED_DATA = $(sort $(patsubst published-file:%,%,$(filter published-file:%,$(CASE_FACTS))))
FACTS_DATA = $(foreach f,sigma-beam sigma-mass se-beam se-mass sigma-beam-wide sigma-mass-wide se-beam-exact,data/pm1-$f.dat) \
    $(foreach c,$(CASES),$(call case_data,$c)) $(PUBLISHED_DATA)
# The bounds of its rules alone, which a figure draws without waiting for
# every run that the facts read.
data/report-bounds.dat: $(BIN)/report-facts
	$(call step,FACTS,$(BIN)/report-facts -q -o $@ claims=none count_published=no)
data/report-facts.dat: report/claims.tsv tests/published.tsv $(BIN)/report-facts $(FACTS_DATA) \
                      $(READING_DATA) $(TABLE3_DATA) data/settings.dat
	$(call step,FACTS,$(BIN)/report-facts -q -o $@ claims=report/claims.tsv published=tests/published.tsv \
	    cases='$(FIGURE_CASES)' reading_matches='$(READING_DATA)' table3_files='$(TABLE3_DATA)' \
	    settings_file=data/settings.dat root_steps_file=data/pm1-sigma-mass.dat)

# The candidate readings drawn (make readings, and the report): each case
# with a published sigma, its readings' matched sigma against the number
# of modes.
PUBLISHED_CASES = $(foreach c,$(CASES),$(if $(call case_fact,$c,published),$c))
READINGS_FIGURE_INPUTS = figures/readings.gp figures/style.gp figures/wrap.awk tests/published.tsv bin/datum data/report-facts.dat \
    $(filter $(foreach c,$(PUBLISHED_CASES),data/$c-%),$(READING_DATA)) \
    $(foreach c,$(PUBLISHED_CASES),data/$c-match.dat data/$c-numerical.dat data/$c-case.dat)
figures/readings.png figures/readings.pdf figures/readings-narrow.png: figures/readings%: $(READINGS_FIGURE_INPUTS) $(call setting,READINGS)
	$(call step,PLOT,sh figures/plot.sh $(if $(filter -narrow.png,$*),narrow,$(patsubst .%,%,$*)) $@ $< \
	    cases='$(PUBLISHED_CASES)' readings='$(READINGS)')
readings: figures/readings.png figures/readings.pdf figures/readings-narrow.png
# The match drawn (make matching, and the report): each case with a
# published sigma, PM1's tau_b against sigma with the run's beat period.
figures/matching.png figures/matching.pdf figures/matching-narrow.png: figures/matching%: \
        figures/matching.gp $(sort $(foreach c,$(PUBLISHED_CASES),$(call case_matching_inputs,$c)))
	$(call step,PLOT,sh figures/plot.sh $(if $(filter -narrow.png,$*),narrow,$(patsubst .%,%,$*)) $@ $< \
	    cases='$(PUBLISHED_CASES)')
matching: figures/matching.png figures/matching.pdf figures/matching-narrow.png

# The continuum study where make continuum has built it (all of its
# tables and figures), else none: the report then says it is not built.
REPORT_CONTINUUM = $(if $(filter $(words $(CONTINUUM_DATA)),$(words $(wildcard $(CONTINUUM_DATA)))),\
    $(CONTINUUM_DATA) $(foreach c,$(CASES),figures/continuum/$c.png) data/continuum-facts.dat)
# Its decisions (solvers/continuum-facts.c), the file the continuum
# section's scripts read, or nothing where the study is not built.
CONTINUUM_FACTS = $(filter data/continuum-facts.dat,$(REPORT_CONTINUUM))
data/continuum-facts.dat: $(CONTINUUM_DATA) tests/published.tsv $(BIN)/continuum-facts \
                          $(foreach c,$(CASES),data/$c-numerical.dat) $(call setting,CONTINUUM_MODELS)
	$(call step,FACTS,$(BIN)/continuum-facts -q -o $@ study_cases='$(CASES)' study_models='$(CONTINUUM_MODELS)' \
	    static_cases='$(CONTINUUM_STATIC_CASES)' published=tests/published.tsv)

# The atlas the report shows: the default one where make atlas has built
# it, else the quick one, which the report builds (report/atlas-section.sh).
REPORT_ATLAS = $(if $(wildcard report/atlas.md),report/atlas,report/atlas-quick)
# Its counts summed over its families, for the abstract: the facts files
# its own make wrote, found when it has run.
REPORT_ATLAS_DATA = data/atlas/$(if $(wildcard report/atlas.md),default,quick)
data/atlas-summary.dat: $(REPORT_ATLAS).md $(BIN)/atlas-facts
	$(call step,FACTS,$(BIN)/atlas-facts -q -o $@ family_facts="$$(ls $(REPORT_ATLAS_DATA)/facts/*.dat | paste -sd ' ')" \
	    atlas_name=$(notdir $(REPORT_ATLAS_DATA)))
# The continuum study's models, corrected cases and facts, for its scripts.
report/report.md: export CASES := $(CASES)
report/report.md: export READING_DATA := $(READING_DATA)
report/report.md: export FIGURE_CASES := $(FIGURE_CASES)
report/report.md: export CONTINUUM_MODELS := $(CONTINUUM_MODELS)
report/report.md: export CONTINUUM_STATIC_CASES := $(CONTINUUM_STATIC_CASES)
report/report.md: export CONTINUUM_FACTS := $(CONTINUUM_FACTS)
report/report.md: report/make-report.sh report/lookup.sh report/figures.tsv report/claims.tsv report/paper.tsv tests/published.tsv \
                  tests/check-published.sh $(BIN)/datum report/atlas-section.sh report/atlas-findings.sh report/environment.sh \
                  $(wildcard report/text/*.md) $(foreach f,$(FIGURES),report/judgements/$f.md) \
                  report/table1.md report/table2.md report/table3.md report/table4.md data/settings.dat \
                  data/report-facts.dat data/atlas-summary.dat \
                  $(foreach f,$(FIGURES),figures/$f.png figures/$f.pdf figures/$f-narrow.png) $(READING_DATA) \
                  figures/readings.png figures/readings.pdf figures/readings-narrow.png \
                  figures/matching.png figures/matching.pdf figures/matching-narrow.png \
                  $(foreach c,$(CASES),$(call case_data,$c)) $(REPORT_ATLAS).md $(REPORT_ATLAS).html \
                  report/continuum-section.sh report/continuum-verdict.sh $(REPORT_CONTINUUM) \
                  $(call setting,READINGS) $(call setting,CONTINUUM_MODELS)
	$(call markdown,report/make-report.sh)
# The page links each case's page, which it therefore needs.
report/report.html: report/report.md $(HTML_PAGE) $(foreach c,$(CASES),report/cases/$c.html)
	$(call html_page,Reproduction report)
# The run times of the steps up to the report: after it, and not an input
# of it, since they change from run to run.
report/timings.md: report/report.md report/timings.sh report/lookup.sh
	$(call markdown,report/timings.sh build/steps.log)
report/timings.html: report/timings.md $(HTML_PAGE)
	$(call html_page,Run times)
report/reading-notes.html: report/reading-notes.md $(HTML_PAGE)
	$(call html_page,Reading notes)
report: report/report.md report/report.html report/timings.html report/reading-notes.html \
        $(foreach c,$(CASES),report/cases/$c.html)

.PHONY: table1 table2 table3 table4
