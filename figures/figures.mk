# The figures: every one drawn three times by the same gnuplot script, as a
# PDF, a PNG and a phone's narrower PNG (figures/style.gp); the PDF's
# creation date is pinned so that reruns are byte-identical.  What each figure plots is listed in report/figures.tsv,
# read here for the dependencies (data/registry.awk) and by the report for
# the provenance; CASE there stands for the case whose file lists the
# figure (params/cases/), which make passes to the script.
FIGURES = fig01 fig02 fig03 fig04 fig05 fig06 fig07 fig08 fig09 fig10 \
          fig11 fig12 fig13 fig14 fig15 fig16 fig17
figure_inputs = $(subst CASE,$(call case_of_figure,$1),$(subst $(comma), ,$(patsubst inputs:$1=%,%,$(filter \
    inputs:$1=%,$(CASE_FACTS)))))
# What a response figure (figures/response.gp) of a case reads besides its
# data, and the variables make gives it.
RESPONSE_INPUTS = figures/response.gp figures/envelope.awk tests/published.tsv bin/datum
response_vars = case=$1 parfile=$(call case_par,$1) paper=$(if $(call case_fact,$1,published),1,0)
figure_vars = $(if $(call case_of_figure,$1),$(call response_vars,$(call case_of_figure,$1)))
figure_prerequisites = figures/$1.gp figures/style.gp figures/wrap.awk bin/datum report/figures.tsv $(call figure_inputs,$1) \
    $(if $(call case_of_figure,$1),$(RESPONSE_INPUTS))
figures/%.pdf: $$(call figure_prerequisites,$$*)
	$(call step,PLOT,sh figures/plot.sh pdf $@ $< $(call figure_vars,$*))
figures/%.png: $$(call figure_prerequisites,$$*)
	$(call step,PLOT,sh figures/plot.sh png $@ $< $(call figure_vars,$*))
figures/%-narrow.png: $$(call figure_prerequisites,$$*)
	$(call step,PLOT,sh figures/plot.sh narrow $@ $< $(call figure_vars,$*))

# A case's own mass and tip figures (make case; figures/case.gp).
case_figure_inputs = figures/case.gp figures/style.gp $(RESPONSE_INPUTS) $(call case_data,$1)
case_part = $(lastword $(subst -, ,$1))
case_of_part = $(patsubst %-$(call case_part,$1),%,$1)
figures/cases/%.png: $$(call case_figure_inputs,$$(call case_of_part,$$*))
	$(call step,PLOT,sh figures/plot.sh png $@ $< $(call response_vars,$(call case_of_part,$*)) part=$(call case_part,$*))
figures/cases/%.pdf: $$(call case_figure_inputs,$$(call case_of_part,$$*))
	$(call step,PLOT,sh figures/plot.sh pdf $@ $< $(call response_vars,$(call case_of_part,$*)) part=$(call case_part,$*))
# A case's match drawn for its page (figures/matching.gp), about the
# published sigma too where the paper has one; the shorter stem makes
# these rules, not the two above, draw figures/cases/NAME-matching.*.
# What it reads of a case is what the report's figure of every published
# case reads (report/report.mk).
case_matching_inputs = figures/matching.gp figures/style.gp figures/wrap.awk tests/published.tsv bin/datum \
    $(foreach k,pm1-tau match numerical case $(if $(call case_fact,$1,published),published-summary pm1-tau-published),data/$1-$k.dat)
figures/cases/%-matching.png: $$(call case_matching_inputs,$$*)
	$(call step,PLOT,sh figures/plot.sh png $@ $< cases='$*')
figures/cases/%-matching.pdf: $$(call case_matching_inputs,$$*)
	$(call step,PLOT,sh figures/plot.sh pdf $@ $< cases='$*')

$(FIGURES): %: figures/%.pdf figures/%.png figures/%-narrow.png
# Every case of the registry is drawn: the paper's in their figures, any
# other in its own.
figures: $(FIGURES) table1 table2 table3 table4 $(foreach c,$(CASES),$(call case_figures,$c))

.PHONY: $(FIGURES)
