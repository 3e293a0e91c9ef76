# The data of Table 3, of the perturbation sweeps of Figures 6-13, and of
# the cases of Figures 2-5 and 14-17: one parameter file per case
# (params/CASE.par) feeds the numerical model, the beat-period match
# (Algorithm 4.1), the perturbation solution at the matched sigma, and the
# spectra.

data/table3-%.dat: params/table3-%.par $(BIN)/fem-frequencies
	$(call step,FEM,$(BIN)/fem-frequencies -q -o $@ $<)

data/pm1-%.dat: params/pm1-%.par $(BIN)/perturb-elliptic
	$(call step,PM1,$(BIN)/perturb-elliptic -q -o $@ $<)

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
SETTINGS += CERTIFICATE_TIGHT CERTIFICATE_SECOND RUN_COLUMNS HISTORY_COLUMNS PSD_SEGMENT
CERTIFICATE = $(call setting,CERTIFICATE_TIGHT) $(call setting,CERTIFICATE_SECOND)
# The runs keep only the column the beat detector reads.
RUN_COLUMNS = tip
comma := ,
# $(call integrate,PARAMFILE,ARGS): the run $@.
integrate = $(call step,RUN,$(LAUNCH) $(BIN)/galerkin-integrate -q -o $@ $1 $2)
# A measurement whose certificate fails is made again from runs at a
# tenth of every tolerance while the run's rtol stays above RTOL_FLOOR,
# the least that galerkin-integrate takes, to which the certificate's runs
# are clamped; it records the rtol that certified it (data/certified.sh).
RTOL_FLOOR = 1e-15
SETTINGS += RTOL_FLOOR
# $(call certified,PROGRAM,OUT,PAR,RUN,TIGHT,SECOND,ARGS): OUT measured by
# PROGRAM, refined until certified; ARGS make a refined run of PAR.
# What data/certified.sh runs besides PROGRAM, for the rules that call it.
CERTIFIED_TOOLS = data/certified.sh $(BIN)/datum $(BIN)/galerkin-integrate $(call setting,RTOL_FLOOR)
certified = env BIN=$(BIN) LAUNCH='$(LAUNCH)' CERTIFICATE_TIGHT='$(CERTIFICATE_TIGHT)' \
    CERTIFICATE_SECOND='$(CERTIFICATE_SECOND)' FLOOR=$(RTOL_FLOOR) sh data/certified.sh $1 $2 $3 $4 $5 $6 $7
# $(call match,RUN,TIGHT,SECOND,ARGS): the match $@ of the run of $<.
match = $(call step,MATCH,$(call certified,sigma-match,$@,$<,$1,$2,$3,$4))

CASES = fig02-03 fig04-05 fig14-15 fig16-17
# A history keeps only the columns its readers use: s and the tip
# (sigma-match's `column`, the envelopes and the spectra).
HISTORY_COLUMNS = s tip
data/%-numerical.dat: params/%.par $(BIN)/galerkin-integrate $(call setting,HISTORY_COLUMNS)
	$(call integrate,$<,columns='$(HISTORY_COLUMNS)')
data/runs/%-tight.dat: params/%.par $(BIN)/galerkin-integrate $(CERTIFICATE) $(call setting,RUN_COLUMNS)
	$(call integrate,$<,columns='$(RUN_COLUMNS)' $(CERTIFICATE_TIGHT))
data/runs/%-second.dat: params/%.par $(BIN)/galerkin-integrate $(CERTIFICATE) $(call setting,RUN_COLUMNS)
	$(call integrate,$<,columns='$(RUN_COLUMNS)' $(CERTIFICATE_SECOND))
data/%-match.dat: params/%.par data/%-numerical.dat data/runs/%-tight.dat data/runs/%-second.dat $(BIN)/sigma-match \
                  $(CERTIFIED_TOOLS)
	$(call match,data/$*-numerical.dat,data/runs/$*-tight.dat,data/runs/$*-second.dat,columns='$(RUN_COLUMNS)')

# What the figures draw of a history is its envelope (solvers/envelope.c):
# least and greatest sample in each of 1000 time bins, about one a pixel
# column of a figure's panel, which keeps every extremum and draws what the
# dense line draws there.  The perturbation histories are kept only as
# envelopes.
data/%-numerical-envelope.dat: params/%.par data/%-numerical.dat $(BIN)/envelope
	$(call step,ENVEL,$(BIN)/envelope -q -o $@ $< in=data/$*-numerical.dat columns='s tip')

# The perturbation history of the case at its matched sigma (with the
# paper's eq. 41 phases for the -eq41 one), an intermediate file of its
# envelope.
perturbation = $(call step,PM1,$(BIN)/perturb-elliptic -q -o $@ $< $1 \
    sigma=$$($(BIN)/datum data/$*-match.dat '#sigma'))
data/runs/%-perturbation.dat: params/%.par data/%-match.dat $(BIN)/perturb-elliptic $(BIN)/datum
	$(call perturbation,)
data/runs/%-eq41.dat: params/%.par data/%-match.dat $(BIN)/perturb-elliptic $(BIN)/datum
	$(call perturbation,phases=eq41)
data/%-perturbation-envelope.dat: params/%.par data/runs/%-perturbation.dat $(BIN)/envelope
	$(call step,ENVEL,$(BIN)/envelope -q -o $@ $< in=data/runs/$*-perturbation.dat columns='s1 tip phi1 phi2')
data/%-eq41-envelope.dat: params/%.par data/runs/%-eq41.dat $(BIN)/envelope
	$(call step,ENVEL,$(BIN)/envelope -q -o $@ $< in=data/runs/$*-eq41.dat columns='phi1 phi2')
# The perturbation solution at the published sigma, which the figures draw
# beside the one at our matched sigma, so that a reader sees which fits,
# and the closed-form summaries (tau_b, amplitudes) at both.
published_sigma = $(BIN)/perturb-elliptic -q -o $@ $< $1 \
    sigma=$$($(BIN)/datum tests/published.tsv published 'file=data/$*-match.dat&column=\#sigma')
data/runs/%-published.dat: params/%.par tests/published.tsv $(BIN)/perturb-elliptic $(BIN)/datum
	$(call step,PM1,$(published_sigma))
data/%-published-summary.dat: params/%.par tests/published.tsv $(BIN)/perturb-elliptic $(BIN)/datum
	$(call step,PM1,$(call published_sigma,run=summary))
data/%-matched-summary.dat: params/%.par data/%-match.dat $(BIN)/perturb-elliptic $(BIN)/datum
	$(call perturbation,run=summary)
data/%-published-envelope.dat: params/%.par data/runs/%-published.dat $(BIN)/envelope
	$(call step,ENVEL,$(BIN)/envelope -q -o $@ $< in=data/runs/$*-published.dat columns='s1 tip')

# Spectrogram and power spectrum of the mass (column s) and of the tip.
# The power spectra average segments of PSD_SEGMENT points, not the
# spectrogram's: a resolution of about 0.01 omega_1 resolves the lines.
PSD_SEGMENT = 8192
stft = $(call step,STFT,$(BIN)/stft -q -o $@ $< in=data/$*-numerical.dat $1)
data/%-spectrogram-mass.dat: params/%.par data/%-numerical.dat $(BIN)/stft
	$(call stft,column=s mode=spectrogram detrend=mean)
data/%-spectrogram-tip.dat: params/%.par data/%-numerical.dat $(BIN)/stft
	$(call stft,column=tip mode=spectrogram)
data/%-psd-mass.dat: params/%.par data/%-numerical.dat $(BIN)/stft $(call setting,PSD_SEGMENT)
	$(call stft,column=s mode=psd detrend=mean segment=$(PSD_SEGMENT))
data/%-psd-tip.dat: params/%.par data/%-numerical.dat $(BIN)/stft $(call setting,PSD_SEGMENT)
	$(call stft,column=tip mode=psd segment=$(PSD_SEGMENT))

case_data = $(foreach k,numerical numerical-envelope match perturbation-envelope published-envelope \
              published-summary matched-summary \
              spectrogram-mass spectrogram-tip psd-mass psd-tip,data/$1-$k.dat)
# The eq. (41) phases only where a figure draws them (Figures 2-5).
PHASE_CASES = fig02-03 fig04-05
histories: $(foreach c,$(CASES),$(call case_data,$c)) \
           $(foreach c,$(PHASE_CASES),data/$c-eq41-envelope.dat)

# The settings that the report states, as a data file for datum: the
# certificate's tolerance scales, the readings' spans and the atlas's bands.
scale_of = $(patsubst tolerance_scale=%,%,$(filter tolerance_scale=%,$1))
SETTINGS_DATA = CERTIFICATE_TIGHT CERTIFICATE_SECOND READING_PERIODS $(foreach c,$(CASES),READING_PERIODS_$c) \
                ATLAS_CLOSE ATLAS_FAR RTOL_FLOOR
data/settings.dat: data/settings.sh $(foreach v,$(SETTINGS_DATA),$(call setting,$v))
	$(call markdown,data/settings.sh certificate_tight_scale=$(call scale_of,$(CERTIFICATE_TIGHT)) \
	    certificate_second_scale=$(call scale_of,$(CERTIFICATE_SECOND)) reading_periods=$(READING_PERIODS) \
	    $(foreach c,$(CASES),reading_periods_$c=$(or $(READING_PERIODS_$c),$(READING_PERIODS))) \
	    atlas_close=$(ATLAS_CLOSE) atlas_far=$(ATLAS_FAR) rtol_floor=$(RTOL_FLOOR))
