# make deps: the Debian packages that the main job (figures, tables and
# the report) needs and that are missing, with apt-get (through sudo when
# not root), and CVODE built from Debian's source package
# (solvers/sundials.sh; it needs cmake and dpkg-dev).  Named with other
# goals (`make deps figures report`), it comes first and alone: the goals
# are made after it, by a make of their own (the Makefile's top).
# The tests' own packages are installed by the test goals (test-deps,
# SLURM_PACKAGES for check-slurm), so that the first command does not wait
# for a browser, a compiler and MPI that only tests use.  Without
# recommends: nothing here needs them (with them, and the tests' packages,
# apt-get installed 288 packages here: avahi, cups, imagemagick, ...).
DEBIAN_PACKAGES = build-essential cmake dpkg-dev libfftw3-dev libgsl-dev \
                  liblapacke-dev gnuplot-nox fonts-dejavu-core pandoc
# python3-scipy: tests/test-stft.sh; clang and libclang-rt-14-dev: the
# fuzzers; valgrind: tests/test-robust.sh; chromium: tests/test-browser.sh;
# strace: tests/test-cases.sh (the processes make spawns as it parses).
TEST_PACKAGES = python3-scipy clang libclang-rt-14-dev valgrind chromium strace $(DEBIAN_SUNDIALS)
# Debian's own CVODE, only to show that ours gives the same rows
# (tests/test-sundials.sh): the shared libraries, not the -dev package
# with its MPI, PETSc and Fortran.
DEBIAN_SUNDIALS = libsundials-cvode6 libsundials-nvecserial6 \
                  libsundials-sunlinsol3 libsundials-sunmatrix4
SLURM_PACKAGES = slurm-wlm munge
# $(call install_missing,PACKAGES): apt-get installs those not installed.
install_missing = missing=$$(for p in $1; do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | \
	    grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	    sudo=; [ "$$(id -u)" = 0 ] || sudo=sudo; \
	    echo "installing:" $$missing; \
	    $$sudo apt-get update -q && \
	    DEBIAN_FRONTEND=noninteractive $$sudo apt-get install -y -q --no-install-recommends $$missing; \
	fi
deps:
	@$(call install_missing,$(DEBIAN_PACKAGES))
	+@$(MAKE) $(SUNDIALS_STAMP)
test-deps:
	@$(call install_missing,$(TEST_PACKAGES))

.PHONY: deps test-deps
