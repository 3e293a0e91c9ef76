# The dependency graph of the reproduction, one include per step, each kept
# beside what it builds:
#   params/ -> data/ (programs in bin/) -> figures/ and report/.
# `make deps figures report` on a fresh Debian machine, then `make check`.
# Output: one line a step; V=1 prints the commands instead.

.DELETE_ON_ERROR:
.SUFFIXES:
MAKEFLAGS += --no-builtin-rules --no-print-directory
ifneq ($(V),1)
MAKEFLAGS += -s
endif
# What is given to make is data, never shell or make code: a variable set
# on the command line, or a goal, holding one of these characters is
# refused before anything reads it (a setting is then checked against its
# type: solvers/build.mk).
define newline


endef
FORBIDDEN_CHARACTERS := ' " ` $$ ; & | < > ( ) { } \ ! * ? [ ] ~ ^ \# $(newline)
refuse_code = $(foreach c,$(FORBIDDEN_CHARACTERS),$(if $(findstring $c,$2),$(error $1 holds '$c': \
    what is given to make is data, of letters, digits, blanks and . , _ + - = / : @ %)))
$(foreach v,$(.VARIABLES),$(if $(filter command line,$(origin $v)),$(call refuse_code,$v,$(value $v))))
$(foreach g,$(MAKECMDGOALS),$(call refuse_code,the goal '$g',$g))

# Every core, unless the command line says -jN (which wins); sub-makes
# share the top level's jobs.
CORES := $(shell nproc 2>/dev/null || echo 1)
ifeq ($(MAKELEVEL),0)
MAKEFLAGS += -j$(CORES)
endif

# `make deps GOAL...`: deps alone first, then the goals in a make of their
# own, so that no step of theirs (a compile, a plot, pandoc) starts before
# the packages it needs are installed, with or without -j.  That make is
# the top level's for its progress count (TOP_MAKELEVEL).
AFTER_DEPS = $(filter-out deps,$(MAKECMDGOALS))
ifneq ($(and $(filter deps,$(MAKECMDGOALS)),$(AFTER_DEPS)),)
deps $(AFTER_DEPS): deps-then-goals
	@:
deps-then-goals:
	+@$(MAKE) deps
	+@TOP_MAKELEVEL=$$(($(MAKELEVEL) + 1)) $(MAKE) $(AFTER_DEPS)
.PHONY: deps $(AFTER_DEPS) deps-then-goals
else

# Prerequisites may name what their stem computes ($$(call f,$$*)): the
# rules of the cases take their parameter file from the registry so.
.SECONDEXPANSION:
include solvers/build.mk
include solvers/deps.mk
include data/cases.mk
include data/readings.mk
include data/continuum.mk
include data/case.mk
include figures/figures.mk
include report/report.mk
include data/atlas.mk
include tests/check.mk
$(settings_check)
$(settings_rules)

.PHONY: all figures histories readings matching report clean

# make clean keeps build/sundials, the CVODE build (solvers/sundials.sh),
# which no change of ours alters.
clean:
	rm -rf bin data/*.dat data/*.tmp.* data/runs data/atlas data/continuum figures/atlas figures/continuum figures/cases \
	    figures/*.pdf figures/*.png report/cases \
	    report/table*.md report/report.md report/report.html report/timings.md report/timings.html report/reading-notes.html report/atlas*.html \
	    $(wildcard report/atlas*.md) \
	    $(filter-out $(SUNDIALS) $(SUNDIALS).log,$(wildcard build/*))
endif
