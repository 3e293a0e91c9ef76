# The programs (bin/) and the core library they all link (build/).
#
# Provenance: every output names its program and the hash of what the
# program is built from (its source, the core's, the flags; see
# solvers/source-id.sh), not the commit, so that a commit which leaves a
# program's sources alone reruns none of its outputs.

CFLAGS = -std=c11 -O2 -Wall -Wextra -pedantic -D_XOPEN_SOURCE=700
# CVODE from Debian's own source package, optimised (solvers/sundials.sh):
# its headers and static libraries, never the system's.
SUNDIALS = build/sundials
SUNDIALS_STAMP = $(SUNDIALS)/debian-version
SUNDIALS_LIBS = $(patsubst %,$(SUNDIALS)/lib/libsundials_%.a,cvode sunlinsoldense sunmatrixdense nvecserial)
CPPFLAGS = -Isolvers -I$(SUNDIALS)/include
LDLIBS_CORE = $(SUNDIALS_LIBS) -lfftw3 -lgsl -lgslcblas -llapacke -llapack -lblas -lm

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

PROGRAMS = fem-frequencies perturb-elliptic galerkin-integrate stft sigma-match \
           envelope atlas-plan atlas-point atlas-collect datum case-check report-facts \
           continuum-limit continuum-facts atlas-facts
CORE_OBJ = $(patsubst solvers/core/%.c,$(BUILD)/core/%.o,\
             $(filter-out solvers/core/version.c,$(wildcard solvers/core/*.c)))
CORE_HEADERS = $(wildcard solvers/core/*.h)

all: $(addprefix $(BIN)/,$(PROGRAMS))

# $(call step,LABEL,COMMAND): COMMAND makes $@ (in a directory made for
# it); one line "LABEL $@" when it is done, with its time when that is
# long, and k of n when make was asked for a whole goal (solvers/step.sh).
# V=1: the command itself.
ifeq ($(V),1)
step = mkdir -p $(@D) && $2
else
step = sh solvers/step.sh $1 $@ $2
endif
# A make that is a user's at the top level, with its own jobs and
# progress, not a sub-make of this one (the quick atlas, check-slurm's and
# bench-pipeline's makes): none of this make's own variables.
as_top_level = env -u MAKEFLAGS -u MAKELEVEL -u PROGRESS_FILE -u PROGRESS_TOTAL -u TOP_MAKELEVEL
# k of n: a make at the top level that is to do its work (not -n or -q)
# first counts the steps of its goals with a dry run; each step then adds
# one line to PROGRESS_FILE.  Sub-makes share both.  The top level is
# make's own, or the one that `make deps GOAL...` starts (TOP_MAKELEVEL).
make_flags = $(filter-out -%,$(firstword $(MAKEFLAGS)))
# $(call shell_quote,TEXT): TEXT as one word for the shell, whatever it holds.
shell_quote = '$(subst ','\'',$1)'
# The command line's variables, NAME=VALUE each quoted, for a make of its own.
command_line_variables = $(foreach v,$(.VARIABLES),$(if $(filter command line,$(origin $v)),$(call \
    shell_quote,$v=$(value $v))))
# The atlas (data/atlas.mk) counts its own points; a dry run of it would
# plan it.
counted_goal = $(filter-out atlas atlas-locked atlas-quick atlas-points atlas-tables check-slurm bench% fuzz clean,$(or $(MAKECMDGOALS),all))
ifeq ($(MAKELEVEL)$(V)$(findstring n,$(make_flags))$(findstring q,$(make_flags))$(if $(counted_goal),,none),$(or $(TOP_MAKELEVEL),0))
# The dry run gets the command line's variables (CASE=..., a setting),
# since $(shell) passes it no MAKEFLAGS.
export PROGRESS_TOTAL := $(shell $(MAKE) -n $(MAKECMDGOALS) $(command_line_variables) 2>/dev/null | grep -c '^sh solvers/step.sh')
export PROGRESS_FILE := build/progress/$(shell echo $$PPID)
$(shell mkdir -p build/progress && : > $(PROGRESS_FILE))
endif

# The flags and each program's source id are stamps, rewritten by their
# rules only when they change, so that a change rebuilds exactly what it
# reaches; nothing is written as the Makefile is read.  The flags' stamp
# is out of date when its text differs from the flags (read without a
# process); an id, when a source it hashes is newer.
# A value's stamp: $(call stamp_stale,STAMP,VALUE) is a prerequisite that
# makes STAMP out of date where it does not hold VALUE (read without a
# process), and write_stamp its recipe, the value in SETTING_VALUE.
same_text = $(and $(findstring x$1,x$2),$(findstring x$2,x$1))
stamp_stale = $(if $(call same_text,$(file <$1),$2),,setting-changed)
write_stamp = @mkdir -p $(@D) && printf '%s\n' "$$SETTING_VALUE" > $@.tmp.$$$$ && mv $@.tmp.$$$$ $@
.PHONY: setting-changed
BUILD_FLAGS = $(CC) $(CPPFLAGS) $(CFLAGS) $(LDFLAGS) $(LDLIBS_CORE)
$(BUILD)/flags.stamp: export SETTING_VALUE = $(BUILD_FLAGS)
$(BUILD)/flags.stamp: $(call stamp_stale,$(BUILD)/flags.stamp,$(BUILD_FLAGS))
	$(write_stamp)
CORE_SOURCES = $(wildcard solvers/core/*.c solvers/core/*.h)
own_sources = $(if $(filter tests,$1),$(wildcard tests/*.c tests/*.h),solvers/$1.c)
$(BUILD)/id/%.id: $$(call own_sources,$$*) $(CORE_SOURCES) $(BUILD)/flags.stamp solvers/source-id.sh
	@sh solvers/source-id.sh $@ '$(BUILD_FLAGS)' $(call own_sources,$*)

$(BUILD)/core/%.o: solvers/core/%.c $(CORE_HEADERS) $(BUILD)/flags.stamp
	$(call step,CC,$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<)
# The only file that includes SUNDIALS' headers.
$(BUILD)/core/integrate.o: $(SUNDIALS_STAMP)

$(BUILD)/libcore.a: $(CORE_OBJ)
	$(call step,AR,$(AR) rcs $@ $^)

$(BUILD)/%.o: solvers/%.c $(CORE_HEADERS) $(BUILD)/flags.stamp
	$(call step,CC,$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<)

# The program's source id, as solvers/core/version.c reports it.
$(BUILD)/id/%.o: solvers/core/version.c $(BUILD)/id/%.id
	$(call step,CC,$(CC) $(CPPFLAGS) $(CFLAGS) -DPROJECT_VERSION='"sources:'$$(cat $(BUILD)/id/$*.id)'"' -c -o $@ $<)

$(BIN)/%: $(BUILD)/%.o $(BUILD)/id/%.o $(BUILD)/libcore.a $(SUNDIALS_STAMP)
	$(call step,LD,$(CC) $(LDFLAGS) -o $@ $(filter %.o %.a,$^) $(LDLIBS_CORE))

$(BUILD)/tests/%.o: tests/%.c tests/check.h $(CORE_HEADERS) $(BUILD)/flags.stamp
	$(call step,CC,$(CC) $(CPPFLAGS) -Itests $(CFLAGS) -c -o $@ $<)

$(BUILD)/tests/%: $(BUILD)/tests/%.o $(BUILD)/id/tests.o $(BUILD)/libcore.a $(SUNDIALS_STAMP)
	$(call step,LD,$(CC) $(LDFLAGS) -o $@ $(filter %.o %.a,$^) -lquadmath $(LDLIBS_CORE))

$(SUNDIALS_STAMP): solvers/sundials.sh
	$(call step,BUILD,sh solvers/sundials.sh $(SUNDIALS))

# The report's two kinds of page, which every part of the pipeline writes
# (report/markdown.sh, report/html-page.sh).
# $(call markdown,SCRIPT ARGS): the Markdown $@, the output of a report
# script (through a temporary, so that a failed script leaves no page).
markdown = $(call step,TEXT,sh report/markdown.sh $@ $1)
# $(call html_page,TITLE[,CSS]): the HTML page $@ of the Markdown $<, with
# the style sheet at CSS from the page (report.css beside it by default).
html_page = $(call step,HTML,sh report/html-page.sh '$1' $< $@ $2)
HTML_PAGE = report/html-page.sh report/page.html report/numbers.lua report/report.css

# $(call setting,NAME): the stamp of the Makefile variable NAME, a recipe's
# own setting (certificate scales, reading spans, spectral windows), named
# in SETTINGS.  A stamp holds its setting's value and is remade only when
# the value changes (settings_rules, the Makefile's last line), so that
# what is made with it depends on its value, not on the Makefile's text:
# `make PSD_SEGMENT=4096` reruns the spectra, and only them.  Nothing is
# written while make reads the Makefile: under -n a changed stamp is
# listed and under -q it answers 1, as any other target.  The value
# reaches the shell through the environment, never inside the command.
setting = build/settings/$1
settings_rules = $(foreach v,$(SETTINGS),$(eval build/settings/$v: $(call stamp_stale,build/settings/$v,$($v))))
build/settings/%: export SETTING_VALUE = $($*)
build/settings/%:
	$(write_stamp)
# Each setting's type, TYPE.NAME beside its default: what a value given
# on the command line must be (solvers/settings.awk, run only when one is
# given), so that a value is refused, with the setting's name and why,
# before any recipe or stamp uses it.
given_settings = $(foreach v,$(SETTINGS),$(if $(filter command line environment override,$(origin $v)),$v))
settings_check = $(if $(given_settings),$(if $(filter error,$(shell awk -f solvers/settings.awk \
    $(foreach v,$(given_settings),$(call shell_quote,$v=$(TYPE.$v)=$(value $v))))),$(error \
    the settings above are refused)))
# Their names and types, for tests/test-settings.sh.
settings-types:
	@echo $(foreach v,$(SETTINGS),$v:$(TYPE.$v))
.PHONY: settings-types
