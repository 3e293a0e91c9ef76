# The data of Table 3, of the perturbation sweeps of Figures 6-13, and of
# the cases.  A case is one parameter file: the registry's,
# params/cases/NAME.par (the paper's Figures 2-5 and 14-17, and any case
# put there), or a user's, `make case CASE=FILE`.  Each feeds the same
# rules: its check (bin/case-check), its frequencies, the numerical model,
# the beat-period match (Algorithm 4.1), the perturbation solution at the
# matched sigma, the spectra, and its page (report/cases/NAME.html).

data/table3-%.dat: params/table3-%.par $(BIN)/fem-frequencies
	$(call step,FEM,$(BIN)/fem-frequencies -q -o $@ $<)

data/pm1-%.dat: params/pm1-%.par $(BIN)/perturb-elliptic
	$(call step,PM1,$(BIN)/perturb-elliptic -q -o $@ $<)

# A sigma sweep carried out to |sigma| = 1.4, just inside omega_1 / 2 for
# the heaviest mass at s_e = 0.5, the edge of the perturbation analysis:
# the paper prints no sigma range, so whether the roots meet (Figures 6-7)
# is judged over all of it, in steps of 0.001.  The masses and initial
# values are the figure's sweep's.
WIDE_SWEEP = sweep_min=-1.4 sweep_max=1.4 sweep_points=2801
data/pm1-%-wide.dat: params/pm1-%.par $(BIN)/perturb-elliptic
	$(call step,PM1,$(BIN)/perturb-elliptic -q -o $@ $< $(WIDE_SWEEP))

# A sweep at exact tuning, sigma = 0: where a caption prints no sigma and
# the sweep's is a choice of ours (Figure 12's, data/pm1-se-beam.dat), its
# claim is decided again there (report/claims.tsv, FILE ALSO).
data/pm1-%-exact.dat: params/pm1-%.par $(BIN)/perturb-elliptic
	$(call step,PM1,$(BIN)/perturb-elliptic -q -o $@ $< sigma=0)

# The registry, and what make reads of it (data/registry.awk): one
# process as the Makefile is read.  CASE, where given, is a registry
# case's name or a file anywhere (a path, or NAME.par).
CASE_DIR = params/cases
REGISTRY := $(sort $(wildcard $(CASE_DIR)/*.par))
# The characters a CASE may hold, so that it reaches the shell as a word.
CASE_CHARS = a b c d e f g h i j k l m n o p q r s t u v w x y z A B C D E F G H I J K L M N O P Q R S T U V W X Y Z \
    0 1 2 3 4 5 6 7 8 9 _ . / -
without_chars = $(if $2,$(call without_chars,$(subst $(firstword $2),,$1),$(wordlist 2,$(words $2),$2)),$1)
ifneq ($(CASE),)
ifneq ($(words $(CASE))$(call without_chars,$(CASE),$(CASE_CHARS)),1)
$(error CASE '$(CASE)': a case's name or file is one word of letters, digits, '_', '.', '/' and '-')
endif
ifeq ($(findstring /,$(CASE))$(filter %.par,$(CASE)),)
CASE_FILE := $(CASE_DIR)/$(CASE).par
ifeq ($(filter $(CASE_FILE),$(REGISTRY)),)
$(error CASE '$(CASE)': no case of that name in $(CASE_DIR)/ (a file of your own: CASE=PATH/NAME.par))
endif
else
CASE_FILE := $(CASE)
ifeq ($(wildcard $(CASE_FILE)),)
$(error CASE '$(CASE)': no such file)
endif
ifneq ($(wildcard $(CASE_FILE)/.),)
$(error CASE '$(CASE)': a directory, not a case's file)
endif
endif
endif
# The user's case: CASE_FILE where it is not a registry file.
USER_CASE := $(if $(filter $(abspath $(CASE_FILE)),$(abspath $(REGISTRY))),,$(CASE_FILE))
CASE_FACTS := $(shell awk -v user='$(USER_CASE)' -f data/registry.awk report/figures.tsv tests/published.tsv \
    $(REGISTRY) $(USER_CASE))
ifneq ($(filter error,$(CASE_FACTS)),)
$(error the case files above are refused)
endif
# The registry's cases, which make figures, readings and report make, and
# the case that make case makes (its file's name less .par).
CASES := $(filter-out $(basename $(notdir $(USER_CASE))),$(patsubst case:%,%,$(filter case:%,$(CASE_FACTS))))
CASE_NAME := $(basename $(notdir $(CASE_FILE)))
# $(call case_fact,CASE,KEY): the value the case's file gives KEY, as words.
case_fact = $(subst $(comma), ,$(patsubst $1:$2=%,%,$(filter $1:$2=%,$(CASE_FACTS))))
# $(call case_par,CASE): its parameter file, or a name that no rule makes
# (for a stem that is no case, so that the rule does not apply).
case_par = $(or $(call case_fact,$1,file),no-such-case/$1.par)
# $(call case_of_figure,FIG): the case a figure of the paper draws.
case_of_figure = $(patsubst figure:$1=%,%,$(filter figure:$1=%,$(CASE_FACTS)))
# $(call cases_of_table,N): the cases the paper's Table N compares.
cases_of_table = $(foreach c,$(CASES),$(if $(filter $1,$(call case_fact,$c,table)),$c))
# The case's native reading: its model, with its mode count but for NM1.
native = $(call case_fact,$1,model)$(if $(filter nm1,$(call case_fact,$1,model)),,-$(call case_fact,$1,modes))
comma := ,


# The check of a case, first: every other step of it waits for it.
data/%-case.dat: $$(call case_par,$$*) $(BIN)/case-check
	$(call step,CASE,$(BIN)/case-check -q -o $@ $<)
# The case's natural frequencies, finite elements beside the exact ones
# and its model's Galerkin ones: four, or as many as its modes where fewer.
case_frequencies = $(or $(filter 1 2 3,$(call case_fact,$1,modes)),4)
data/%-frequencies.dat: $$(call case_par,$$*) $(BIN)/fem-frequencies | data/%-case.dat
	$(call step,FEM,$(BIN)/fem-frequencies -q -o $@ $< frequencies=$(call case_frequencies,$*))

# LAUNCH: a command prefix for the integrations and matches, empty here
# (e.g. LAUNCH='srun -n1 -c1 --quiet' inside a Slurm allocation).
LAUNCH =

# Convergence certificates.  Every beat period is measured three times:
# in its run, in the same run at a hundredth of its tolerances, and with
# CVODE Adams (the independent second integrator) at a thousandth, since
# CVODE is the less accurate of the two at equal tolerance; sigma-match
# certifies the match when the period changes by less than tau_tolerance.
# Each run is a target of its own (make -j and LAUNCH spread them); the
# certificate's runs, in data/runs/, are make's intermediate files: made
# when a match needs them, removed when make is done.
CERTIFICATE_TIGHT = tolerance_scale=0.01
CERTIFICATE_SECOND = method=adams tolerance_scale=0.001
SETTINGS += CERTIFICATE_TIGHT CERTIFICATE_SECOND RUN_COLUMNS HISTORY_COLUMNS PSD_SEGMENT FINE_SEGMENTS
TYPE.CERTIFICATE_TIGHT = assignments
TYPE.CERTIFICATE_SECOND = assignments
CERTIFICATE = $(call setting,CERTIFICATE_TIGHT) $(call setting,CERTIFICATE_SECOND)
# The runs keep only the column the beat detector reads.
RUN_COLUMNS = tip
TYPE.RUN_COLUMNS = words
# $(call integrate,PARAMFILE,ARGS): the run $@.
integrate = $(call step,RUN,$(LAUNCH) $(BIN)/galerkin-integrate -q -o $@ $1 $2)
# A measurement whose certificate fails is made again from runs at a
# tenth of every tolerance while the run's rtol stays above RTOL_FLOOR,
# the least that galerkin-integrate takes, to which the certificate's runs
# are clamped; it records the rtol that certified it (data/certified.sh).
RTOL_FLOOR = 1e-15
SETTINGS += RTOL_FLOOR
TYPE.RTOL_FLOOR = number
# $(call certified,PROGRAM,OUT,PAR,RUN,TIGHT,SECOND,ARGS): OUT measured by
# PROGRAM, refined until certified; ARGS make a refined run of PAR.
# What data/certified.sh runs besides PROGRAM, for the rules that call it.
CERTIFIED_TOOLS = data/certified.sh $(BIN)/datum $(BIN)/galerkin-integrate $(call setting,RTOL_FLOOR)
certified = env BIN=$(BIN) LAUNCH='$(LAUNCH)' CERTIFICATE_TIGHT='$(CERTIFICATE_TIGHT)' \
    CERTIFICATE_SECOND='$(CERTIFICATE_SECOND)' FLOOR=$(RTOL_FLOOR) sh data/certified.sh $1 $2 $3 $4 $5 $6 $7
# $(call match,RUN,TIGHT,SECOND,ARGS): the match $@ of the run of $<.
match = $(call step,MATCH,$(call certified,sigma-match,$@,$<,$1,$2,$3,$4))

# A history keeps only the columns its readers use: s and the tip
# (sigma-match's `column`, the envelopes and the spectra).
HISTORY_COLUMNS = s tip
TYPE.HISTORY_COLUMNS = words
data/%-numerical.dat: $$(call case_par,$$*) $(BIN)/galerkin-integrate $(call setting,HISTORY_COLUMNS) | data/%-case.dat
	$(call integrate,$<,columns='$(HISTORY_COLUMNS)')

# What the figures draw of a history is its envelope (solvers/envelope.c):
# least and greatest sample in each of 1000 time bins, about one a pixel
# column of a figure's panel, which keeps every extremum and draws what the
# dense line draws there.  The perturbation histories are kept only as
# envelopes.
data/%-numerical-envelope.dat: $$(call case_par,$$*) data/%-numerical.dat $(BIN)/envelope
	$(call step,ENVEL,$(BIN)/envelope -q -o $@ $< in=data/$*-numerical.dat columns='s tip')

# The perturbation history of the case at its matched sigma (with the
# paper's eq. 41 phases for the -eq41 one), an intermediate file of its
# envelope.
perturbation = $(call step,PM1,$(BIN)/perturb-elliptic -q -o $@ $< $1 \
    sigma=$$($(BIN)/datum data/$*-match.dat '#sigma'))
data/runs/%-perturbation.dat: $$(call case_par,$$*) data/%-match.dat $(BIN)/perturb-elliptic $(BIN)/datum
	$(call perturbation,run=history)
data/runs/%-eq41.dat: $$(call case_par,$$*) data/%-match.dat $(BIN)/perturb-elliptic $(BIN)/datum
	$(call perturbation,run=history phases=eq41)
data/%-perturbation-envelope.dat: $$(call case_par,$$*) data/runs/%-perturbation.dat $(BIN)/envelope
	$(call step,ENVEL,$(BIN)/envelope -q -o $@ $< in=data/runs/$*-perturbation.dat columns='s1 tip phi1 phi2')
data/%-eq41-envelope.dat: $$(call case_par,$$*) data/runs/%-eq41.dat $(BIN)/envelope
	$(call step,ENVEL,$(BIN)/envelope -q -o $@ $< in=data/runs/$*-eq41.dat columns='phi1 phi2')
# The perturbation solution at the published sigma, which the figures draw
# beside the one at our matched sigma, so that a reader sees which fits,
# and the closed-form summaries (tau_b, amplitudes) at both.
published_sigma = $(BIN)/perturb-elliptic -q -o $@ $< $1 \
    sigma=$$($(BIN)/datum tests/published.tsv published 'file=data/$*-match.dat&column=\#sigma')
data/runs/%-published.dat: $$(call case_par,$$*) tests/published.tsv $(BIN)/perturb-elliptic $(BIN)/datum | data/%-case.dat
	$(call step,PM1,$(call published_sigma,run=history))
data/%-published-summary.dat: $$(call case_par,$$*) tests/published.tsv $(BIN)/perturb-elliptic $(BIN)/datum | data/%-case.dat
	$(call step,PM1,$(call published_sigma,run=summary))
data/%-matched-summary.dat: $$(call case_par,$$*) data/%-match.dat $(BIN)/perturb-elliptic $(BIN)/datum
	$(call perturbation,run=summary)
data/%-published-envelope.dat: $$(call case_par,$$*) data/runs/%-published.dat $(BIN)/envelope
	$(call step,ENVEL,$(BIN)/envelope -q -o $@ $< in=data/runs/$*-published.dat columns='s1 tip')
# PM1's beat period against sigma at the case's mass, position and start,
# on the branch that the match takes (sigma-match's, the negative one):
# the curve that Algorithm 4.1 reads the matched sigma from, in equal
# ratios of |sigma| over the decades from near exact tuning to past every
# case's match (figures/matching.gp draws it).
MATCH_CURVE = sweep_min=-0.5 sweep_max=-1e-6 sweep_points=2001
tau_curve = $(call step,PM1,$(BIN)/perturb-elliptic -q -o $@ $< run=sweep sweep=sigma m_list=$$($(BIN)/datum data/$*-case.dat @m) $1)
data/%-pm1-tau.dat: $$(call case_par,$$*) $(BIN)/perturb-elliptic $(BIN)/datum | data/%-case.dat
	$(call tau_curve,sweep_spacing=geometric $(MATCH_CURVE))
# The same curve about the published sigma, in equal steps over
# MATCH_NEAR times its printed tolerance either side: the room that its
# printed digits leave the beat period, which the geometric grid's steps
# are too coarse to show.
MATCH_NEAR = 3
TYPE.MATCH_NEAR = number
SETTINGS += MATCH_NEAR
data/%-pm1-tau-published.dat: $$(call case_par,$$*) data/published-band.sh tests/published.tsv $(BIN)/perturb-elliptic $(BIN)/datum \
        $(call setting,MATCH_NEAR) | data/%-case.dat
	$(call tau_curve,sweep_points=241 $$(BIN=$(BIN) sh data/published-band.sh data/$*-match.dat $(MATCH_NEAR)))

# Spectrogram and power spectrum of the mass (column s) and of the tip.
# The power spectra average segments of PSD_SEGMENT points, not the
# spectrogram's: a resolution of about 0.01 omega_1 resolves the lines.
PSD_SEGMENT = 8192
TYPE.PSD_SEGMENT = count
stft = $(call step,STFT,$(BIN)/stft -q -o $@ $< in=data/$*-numerical.dat $1)
data/%-spectrogram-mass.dat: $$(call case_par,$$*) data/%-numerical.dat $(BIN)/stft
	$(call stft,column=s mode=spectrogram detrend=mean)
data/%-spectrogram-tip.dat: $$(call case_par,$$*) data/%-numerical.dat $(BIN)/stft
	$(call stft,column=tip mode=spectrogram)
# Beside the case's (the paper's) spectrogram, a finer window of ours:
# FINE_SEGMENTS segments a column, which resolves the beats in time where
# the paper's window averages over most of a beat.
FINE_SEGMENTS = 1
TYPE.FINE_SEGMENTS = count
data/%-spectrogram-mass-fine.dat: $$(call case_par,$$*) data/%-numerical.dat $(BIN)/stft $(call setting,FINE_SEGMENTS)
	$(call stft,column=s mode=spectrogram detrend=mean segments=$(FINE_SEGMENTS))
data/%-spectrogram-tip-fine.dat: $$(call case_par,$$*) data/%-numerical.dat $(BIN)/stft $(call setting,FINE_SEGMENTS)
	$(call stft,column=tip mode=spectrogram segments=$(FINE_SEGMENTS))
# The power spectra are taken from a run of their own, sampled finely
# enough that none of the model's frequencies folds back onto their lines
# (data/spectrum-step.sh), with Welch segments of PSD_SEGMENT points of
# the case's own step: as many times more points as the step is finer.
spectrum_step = BIN=$(BIN) sh data/spectrum-step.sh data/$*-numerical.dat data/$*-frequencies.dat
SPECTRUM_INPUTS = data/%-numerical.dat data/%-frequencies.dat data/spectrum-step.sh $(BIN)/datum
data/runs/%-spectrum.dat: $$(call case_par,$$*) $(SPECTRUM_INPUTS) $(BIN)/galerkin-integrate $(call setting,HISTORY_COLUMNS) | data/%-case.dat
	$(call integrate,$<,columns='$(HISTORY_COLUMNS)' dt_out=$$($(spectrum_step) step))
psd = $(call step,STFT,$(BIN)/stft -q -o $@ $< in=data/runs/$*-spectrum.dat mode=psd \
    segment=$$(( $(PSD_SEGMENT) * $$($(spectrum_step)) )) $1)
data/%-psd-mass.dat: $$(call case_par,$$*) data/runs/%-spectrum.dat $(SPECTRUM_INPUTS) $(BIN)/stft $(call setting,PSD_SEGMENT)
	$(call psd,column=s detrend=mean)
data/%-psd-tip.dat: $$(call case_par,$$*) data/runs/%-spectrum.dat $(SPECTRUM_INPUTS) $(BIN)/stft $(call setting,PSD_SEGMENT)
	$(call psd,column=tip)

# $(call case_data,CASE): the data of a case.  The published sigma's
# solution, and PM1's tau_b about it, where tests/published.tsv has one; the eq. (41) phases where
# the case's figures draw them (Figures 2-5).
case_data = $(foreach k,case frequencies numerical numerical-envelope match perturbation-envelope matched-summary pm1-tau \
              spectrogram-mass spectrogram-tip spectrogram-mass-fine spectrogram-tip-fine psd-mass psd-tip \
              $(if $(call case_fact,$1,published),published-envelope published-summary pm1-tau-published) \
              $(if $(filter yes,$(call case_fact,$1,eq41_phases)),eq41-envelope),data/$1-$k.dat)
histories: $(foreach c,$(CASES),$(call case_data,$c))

# The settings that the report states, as a data file for datum: the
# certificate's tolerance scales, the readings' spans and the atlas's bands.
scale_of = $(patsubst tolerance_scale=%,%,$(filter tolerance_scale=%,$1))
SETTINGS_DATA = CERTIFICATE_TIGHT CERTIFICATE_SECOND READING_PERIODS ATLAS_CLOSE ATLAS_FAR RTOL_FLOOR
data/settings.dat: data/settings.sh $(foreach v,$(SETTINGS_DATA),$(call setting,$v)) $(foreach c,$(CASES),$(call case_par,$c))
	$(call markdown,data/settings.sh certificate_tight_scale=$(call scale_of,$(CERTIFICATE_TIGHT)) \
	    certificate_second_scale=$(call scale_of,$(CERTIFICATE_SECOND)) reading_periods=$(READING_PERIODS) \
	    $(foreach c,$(CASES),reading_periods_$c=$(call reading_periods,$c)) \
	    atlas_close=$(ATLAS_CLOSE) atlas_far=$(ATLAS_FAR) rtol_floor=$(RTOL_FLOOR))

# A case's figures: the paper's where the case's file lists them, else its
# own mass and tip figures (figures/cases/NAME-mass.png, -tip.png).
case_figures = $(or $(foreach f,$(call case_fact,$1,figures),figures/$f.png figures/$f.pdf),$(foreach \
    p,mass tip,figures/cases/$1-$p.png figures/cases/$1-$p.pdf))
