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
atlas_make = $(MAKE) ATLAS=$(ATLAS)

# An atlas's name chooses where it writes (data/atlas/NAME, figures/atlas/
# NAME, report/atlas-NAME), so it is checked before anything is made: a
# file that exists, a path make can handle, a plain name, and not the name
# of another atlas (quick, default, full, or params/atlas-NAME.par) unless
# it is that atlas's own file, nor one whose pages git tracks.
atlas_canonical = $(if $(filter default,$1),params/atlas.par,params/atlas-$1.par)
ifneq ($(filter atlas atlas-locked atlas-quick atlas-points atlas-tables,$(MAKECMDGOALS)),)
ifneq ($(words $(ATLAS)),1)
$(error ATLAS='$(ATLAS)': an atlas file's path must not hold blanks)
endif
ifeq ($(wildcard $(ATLAS_PAR)),)
$(error ATLAS=$(ATLAS): no atlas file $(ATLAS_PAR) (a name of params/atlas-NAME.par, default, or a file))
endif
ifeq ($(shell echo '$(ATLAS_NAME)' | grep -Ex '[A-Za-z0-9][A-Za-z0-9_.-]*'),)
$(error ATLAS=$(ATLAS): the atlas name '$(ATLAS_NAME)' (from the file's name) must be letters, digits, '_', '.' or '-', not starting with '.' or '-')
endif
ifneq ($(wildcard $(call atlas_canonical,$(ATLAS_NAME)))$(filter default quick full,$(ATLAS_NAME)),)
ifneq ($(realpath $(ATLAS_PAR)),$(realpath $(call atlas_canonical,$(ATLAS_NAME))))
$(error ATLAS=$(ATLAS): its name '$(ATLAS_NAME)' is that of the atlas $(call atlas_canonical,$(ATLAS_NAME)), whose outputs it would replace; rename the file)
endif
endif
ifneq ($(shell git ls-files -- '$(ATLAS_REPORT).md' '$(ATLAS_REPORT).html' '$(ATLAS_DIR)' '$(ATLAS_FIGURES)' 2>/dev/null),)
$(error ATLAS=$(ATLAS): the atlas '$(ATLAS_NAME)' would write over tracked files ($(ATLAS_REPORT).md or its data); rename the file)
endif
endif

# atlas-plan expands the grid into one parameter file a point, a PM1
# curve file a family and the include points.mk, which lists the points
# (ATLAS_POINTS); make reads it, after making it, only in the steps below
# that need it.
# The family files the plan was made from are its prerequisites too, as
# atlas-plan read them (its plan.d; none before the first plan).
$(ATLAS_DIR)/plan.dat $(ATLAS_DIR)/points.mk &: $(ATLAS_PAR) $(BIN)/atlas-plan
	$(call step,PLAN,$(LAUNCH) $(BIN)/atlas-plan -q -o $(ATLAS_DIR)/plan.dat $(ATLAS_PAR))
-include $(ATLAS_DIR)/plan.d
# Not under make -n or -q, which must change nothing: making the include
# would plan the atlas.  make atlas's own dry run, which counts the points
# to compute once the plan is made (ATLAS_COUNT), reads it.
ifneq ($(filter atlas-points atlas-tables,$(MAKECMDGOALS)),)
ifneq ($(ATLAS_COUNT)$(if $(findstring n,$(make_flags))$(findstring q,$(make_flags)),,yes),)
include $(ATLAS_DIR)/points.mk
endif
endif
# k of n: the points this run has computed so far, as each one finishes,
# of the ATLAS_TODO that make atlas found out of date.
atlas_done = $$(find $(ATLAS_DIR)/points -name '*.dat' -newer $(ATLAS_DIR)/started.stamp | wc -l)

# A point: its run and the certificate's two runs (as for the cases'
# matches), each a target, then the comparison with PM1, made longer (up
# to the atlas's t_max) while it has no beat and refined until certified
# (data/cases.mk's certified), and one progress line.  atlas-point reads the tip's beats and the amplitudes of s and
# alpha1.  The runs are intermediate files, under runs/.
# make atlas makes the tables with ATLAS_TABLES_ONLY set: then a point
# file is only an input, never remade, so that a point whose rerun failed
# leaves the tables to say so (its file is stale) instead of stopping them.
ATLAS_COLUMNS = s alpha1 tip
SETTINGS += ATLAS_COLUMNS
TYPE.ATLAS_COLUMNS = words
atlas_run = $(call integrate,$<,columns='$(ATLAS_COLUMNS)' $1)
ifeq ($(ATLAS_TABLES_ONLY),)
$(ATLAS_DIR)/runs/%.run.dat: $(ATLAS_DIR)/points/%.par $(BIN)/galerkin-integrate $(call setting,ATLAS_COLUMNS)
	$(call atlas_run,)
$(ATLAS_DIR)/runs/%.tight.dat: $(ATLAS_DIR)/points/%.par $(BIN)/galerkin-integrate $(call setting,ATLAS_COLUMNS) $(CERTIFICATE)
	$(call atlas_run,$(CERTIFICATE_TIGHT))
$(ATLAS_DIR)/runs/%.second.dat: $(ATLAS_DIR)/points/%.par $(BIN)/galerkin-integrate $(call setting,ATLAS_COLUMNS) $(CERTIFICATE)
	$(call atlas_run,$(CERTIFICATE_SECOND))
$(ATLAS_DIR)/points/%.dat: $(ATLAS_DIR)/points/%.par $(ATLAS_DIR)/runs/%.run.dat \
        $(ATLAS_DIR)/runs/%.tight.dat $(ATLAS_DIR)/runs/%.second.dat $(BIN)/atlas-point $(CERTIFIED_TOOLS)
	@$(call certified,atlas-point,$@,$<,$(ATLAS_DIR)/runs/$*.run.dat,$(ATLAS_DIR)/runs/$*.tight.dat,$(ATLAS_DIR)/runs/$*.second.dat,columns='$(ATLAS_COLUMNS)')
	@echo "atlas $(ATLAS_NAME): $(atlas_done) of $(ATLAS_TODO), $*:" \
	    $$(awk -f report/atlas-progress.awk $@)
endif

$(ATLAS_DIR)/curves/%.dat: $(ATLAS_DIR)/curves/%.par $(BIN)/perturb-elliptic
	$(call step,PM1,$(LAUNCH) $(BIN)/perturb-elliptic -q -o $@ $<)
# The collector depends on the points that exist: the missing ones are
# its rows with computed = 0, never a reason to stop.  A static pattern
# rule, over the families points.mk names: as a plain pattern rule,
# whose prerequisites all exist, make would prefer it to the points'
# rule, whose runs are still to be made.
$(patsubst %,$(ATLAS_DIR)/%.dat,$(ATLAS_FAMILY_NAMES)): $(ATLAS_DIR)/%.dat: $(ATLAS_PAR) $(ATLAS_DIR)/plan.dat $(BIN)/atlas-collect \
                    $$(wildcard $(ATLAS_DIR)/points/%/*/*.dat $(ATLAS_DIR)/points/%/*/*.par)
	$(call step,TABLE,$(LAUNCH) $(BIN)/atlas-collect -q -o $@ $(ATLAS_PAR) family=$*)

# Each family's figure as a PNG, a phone's narrower PNG and a PDF (PM1
# curves, the numerical points, their relative difference and PM1's
# validity map) and the atlas report.
atlas_plot = $(call step,PLOT,sh figures/plot.sh $1 $@ figures/atlas.gp table=$(ATLAS_DIR)/$*.dat \
    curves=$(ATLAS_DIR)/curves/$*.dat facts=$(ATLAS_DIR)/facts/$*.dat)
ATLAS_PLOT_INPUTS = figures/atlas.gp figures/style.gp figures/wrap.awk $(ATLAS_DIR)/%.dat $(ATLAS_DIR)/curves/%.dat $(ATLAS_DIR)/facts/%.dat
$(ATLAS_FIGURES)/%.png: $(ATLAS_PLOT_INPUTS)
	$(call atlas_plot,png)
$(ATLAS_FIGURES)/%-narrow.png: $(ATLAS_PLOT_INPUTS)
	$(call atlas_plot,narrow)
$(ATLAS_FIGURES)/%.pdf: $(ATLAS_PLOT_INPUTS)
	$(call atlas_plot,pdf)
# The bands of the atlas's verdict: PM1's beat period within ATLAS_CLOSE,
# within ATLAS_FAR, or further from the numerical one (relative).
ATLAS_CLOSE = 0.01
ATLAS_FAR = 0.1
SETTINGS += ATLAS_CLOSE ATLAS_FAR
TYPE.ATLAS_CLOSE = number
TYPE.ATLAS_FAR = number
# What each family shows (solvers/atlas-facts.c), which the pages only
# look up.
$(ATLAS_DIR)/facts/%.dat: $(ATLAS_DIR)/%.dat $(BIN)/atlas-facts data/settings.dat
	$(call step,FACTS,$(BIN)/atlas-facts -q -o $@ in=$< settings_file=data/settings.dat)
$(ATLAS_REPORT).md: report/make-atlas-report.sh report/lookup.sh $(BIN)/datum report/text/atlas-method.md \
                    report/atlas-findings.sh $(ATLAS_DIR)/plan.dat \
                    $(foreach f,$(ATLAS_FAMILY_NAMES),$(ATLAS_DIR)/$f.dat $(ATLAS_DIR)/facts/$f.dat \
                        $(ATLAS_FIGURES)/$f.png $(ATLAS_FIGURES)/$f.pdf $(ATLAS_FIGURES)/$f-narrow.png)
	$(call markdown,report/make-atlas-report.sh $(ATLAS_PAR) $(ATLAS_DIR) $(ATLAS_FIGURES))
$(ATLAS_REPORT).html: $(ATLAS_REPORT).md $(HTML_PAGE)
	$(call html_page,Numerical atlas)

atlas-points: $(addsuffix .dat,$(ATLAS_POINTS))
atlas-tables: $(ATLAS_REPORT).md $(ATLAS_REPORT).html

# make atlas: the plan and its cost first, then every point that is out
# of date (counted by a dry run; -k: a failed point loses nothing else),
# the tables, figures and report whatever failed, and a closing summary.
# Points newer than the start stamp were computed by this run; the others
# were up to date.
# One make atlas at a time on one atlas: a second waits for nothing and
# says so (the lock is data/atlas/NAME.lock, held by flock while it runs).
# make -n and -q run nothing: they say so, and -q answers "not up to date".
ifneq ($(findstring n,$(make_flags))$(findstring q,$(make_flags)),)
atlas:
	@echo "atlas $(ATLAS_NAME): make -n and -q do not plan or run an atlas; make atlas does"
else
atlas:
	@mkdir -p data/atlas
	+@flock -n -E 75 data/atlas/$(ATLAS_NAME).lock $(MAKE) --no-print-directory atlas-locked ATLAS=$(ATLAS); status=$$?; \
	[ $$status -ne 75 ] || echo "make atlas: atlas $(ATLAS_NAME) is being made by another make (data/atlas/$(ATLAS_NAME).lock); wait for it to finish" >&2; \
	exit $$status
endif
atlas-locked:
	+@$(atlas_make) $(ATLAS_DIR)/plan.dat
	@n=$$($(BIN)/datum $(ATLAS_DIR)/plan.dat '#points' 2>/dev/null) && \
	c=$$($(BIN)/datum $(ATLAS_DIR)/plan.dat '#cost_core_seconds' 2>/dev/null) || \
	    { echo "make atlas: $(ATLAS_DIR)/plan.dat is incomplete (no points line): remove it and rerun" >&2; exit 2; }; \
	awk -v n=$$n -v c=$$c 'BEGIN { printf "atlas $(ATLAS_NAME): %d points, estimated %.0f core-seconds (%.0f s on %d cores)\n", \
	    n, c, c / $(ATLAS_CORES), $(ATLAS_CORES) }'
	@touch $(ATLAS_DIR)/started.stamp
	+@todo=$$($(atlas_make) -n atlas-points ATLAS_COUNT=1 | grep -c ' data/certified.sh atlas-point '); \
	echo "atlas $(ATLAS_NAME): $$todo points to compute"; \
	$(atlas_make) -k atlas-points ATLAS_TODO=$$todo; status=$$?; \
	$(atlas_make) atlas-tables ATLAS_TABLES_ONLY=1 || status=1; \
	n=$$(grep -c '^ATLAS_POINTS += ' $(ATLAS_DIR)/points.mk); \
	failed=0; for f in $(ATLAS_DIR)/*.dat; do \
	    failed=$$((failed + $$($(BIN)/datum $$f '#missing' 2>/dev/null || echo 0))); done; \
	new=$$(find $(ATLAS_DIR)/points -name '*.dat' -newer $(ATLAS_DIR)/started.stamp | wc -l); \
	echo "atlas $(ATLAS_NAME): $$n points: $$new computed, $$failed failed, $$((n - new - failed)) skipped as up to date; report $(ATLAS_REPORT).html"; \
	exit $$status
atlas-quick:
	+@$(MAKE) atlas ATLAS=quick
ATLAS_CORES = $(CORES)

# The quick atlas for the report, by its own make (data/atlas.mk) with
# this one's settings; not by $$(MAKE), which make -n would run.
ifneq ($(ATLAS_NAME),quick)
-include data/atlas/quick/plan.d
QUICK_ATLAS_INPUTS = params/atlas-quick.par $(ATLAS_FAMILY_FILES.quick) \
    $(addprefix $(BIN)/,atlas-plan atlas-point atlas-collect atlas-facts galerkin-integrate datum) \
    data/certified.sh report/make-atlas-report.sh report/atlas-findings.sh report/lookup.sh report/text/atlas-method.md figures/atlas.gp figures/wrap.awk \
    figures/style.gp $(HTML_PAGE) data/settings.dat
# Its make decides what to remake, on inputs of its own; the pages are
# then as new as what this make asks of them, or this make would ask again.
report/atlas-quick.md report/atlas-quick.html &: $(QUICK_ATLAS_INPUTS)
	@$(as_top_level) make --no-print-directory -j$(ATLAS_CORES) atlas ATLAS=quick \
	    LAUNCH=$(call shell_quote,$(LAUNCH)) $(foreach v,$(SETTINGS),$(call shell_quote,$v=$($v))) && \
	    touch report/atlas-quick.md report/atlas-quick.html
endif


.PHONY: atlas atlas-locked atlas-quick atlas-points atlas-tables
