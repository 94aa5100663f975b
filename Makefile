# sphtank: libsph (C99) + the sphtank Python package.
# `make help` lists the targets.

PREFIX   ?= /usr/local
CC       ?= cc
BUILD    ?= build
OPT      ?= -O3
# NATIVE=1 (default) compiles for this machine's vector units (AVX2/AVX-512
# make the pair loop about 2x faster); NATIVE=0 for a portable x86-64 build.
NATIVE   ?= 1
WARN      = -std=c99 -Wall -Wextra -pedantic
ifeq ($(WERROR),1)
WARN     += -Werror
endif
ifeq ($(NATIVE),1)
OPT      += -march=native
endif
VERSION  := $(shell cat VERSION)
PKGS      = gsl hdf5
PKG_CFLAGS := $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
PKG_LIBS   := $(shell pkg-config --libs $(PKGS) 2>/dev/null)
CPPFLAGS += -Iinclude $(PKG_CFLAGS) -D_POSIX_C_SOURCE=200809L -DSPH_VERSION_STRING='"$(VERSION)"'
# -fno-trapping-math: no FP traps are ever enabled, and without it GCC will
# not vectorise the pair loop's branches on AVX2 (scalar there: 1.8x slower)
CFLAGS   += $(OPT) $(WARN) -fopenmp -fPIC -g -fno-math-errno -fno-trapping-math
LDLIBS   += $(PKG_LIBS) -lm
SAN       =

SRC  = $(wildcard libsph/*.c)
OBJ  = $(SRC:libsph/%.c=$(BUILD)/obj/%.o)
HDR  = $(wildcard include/sph/*.h) $(wildcard libsph/*.h libsph/*.inc)
LIBA = $(BUILD)/libsph.a
LIBSO = $(BUILD)/libsph.so

TEST_SRC = $(filter-out tests_c/link_example.c tests_c/absorbing_flume.c,$(wildcard tests_c/*.c))
TEST_BIN = $(BUILD)/tests_c/run_tests
FLUME_BIN = $(BUILD)/tests_c/absorbing_flume

VENV   = .venv
PY     = $(VENV)/bin/python
PIP    = $(VENV)/bin/pip
# one pytest worker per core, one OpenMP thread each: the small cases of the
# suite run 1.3x faster side by side than one after another on two threads;
# worksteal, because plain load scheduling hands one worker all the cases
PYTEST = OMP_NUM_THREADS=1 $(PY) -m pytest -q -n auto --dist worksteal --durations=20
PYDEPS = numpy scipy cffi vtk matplotlib tqdm distributed dask-jobqueue pytest hypothesis pytest-xdist mpmath setuptools wheel build
DEB    = build-essential pkg-config libgsl-dev libhdf5-dev libcriterion-dev python3-venv

.PHONY: FORCE all lib help deps test test-c test-py check-asan check-valgrind check-install \
        install uninstall demo run-demo venv python bench study test-extremes test-all docs clean

all: lib

help:
	@echo "sphtank targets:"
	@echo "  make deps           install the Debian packages needed (apt-get as root,"
	@echo "                      otherwise prints the command)"
	@echo "  make / make lib     build $(LIBA) and $(LIBSO) (NATIVE=0: portable, no -march=native)"
	@echo "  make demo           build everything and run the default flume (coarse) into out/"
	@echo "  make test           C tests (Criterion) and Python tests (pytest)"
	@echo "  make test-c         C tests only"
	@echo "  make test-py        Python tests only"
	@echo "  make test-extremes  the whole extremes suite, slow cases included (about 1 h at 624 ns per particle-step; scaled, about 6 h at 3,860)"
	@echo "  make test-all       every test, slow ones included (test plus the slow variants and extremes)"
	@echo "  make check-asan     C tests under AddressSanitizer + UBSan"
	@echo "  make check-valgrind C tests under valgrind --error-exitcode=1"
	@echo "  make check-install  install to a temporary prefix and link a C program"
	@echo "                      against it with pkg-config"
	@echo "  make install        install headers, libraries, libsph.pc (PREFIX=$(PREFIX))"
	@echo "  make venv           create .venv with the Python packages and sphtank"
	@echo "  make bench          speed benchmark (bench/results/)"
	@echo "  make study          accuracy-versus-cost study (bench/results/)"
	@echo "  make docs           the API reference from the docstrings (build/docs/index.html);"
	@echo "                      fails on any warning"
	@echo "  make clean          remove build products"

# --- Debian packages ------------------------------------------------------
deps:
	@missing=""; for p in $(DEB); do \
	  dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -z "$$missing" ]; then echo "all Debian packages present"; \
	elif [ "$$(id -u)" = 0 ]; then \
	  apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y $$missing; \
	else echo "run: sudo apt-get install -y$$missing"; exit 1; fi

# --- library ---------------------------------------------------------------
lib: $(LIBA) $(LIBSO)

# objects are rebuilt when the compiler flags change (NATIVE, OPT, SAN)
FLAGS_STAMP = $(BUILD)/.flags
$(FLAGS_STAMP): FORCE
	@mkdir -p $(BUILD)
	@echo '$(CC) $(CPPFLAGS) $(CFLAGS) $(SAN)' | cmp -s - $@ || \
	  echo '$(CC) $(CPPFLAGS) $(CFLAGS) $(SAN)' > $@

$(BUILD)/obj/%.o: libsph/%.c $(HDR) $(FLAGS_STAMP) VERSION
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(SAN) -c $< -o $@

# the commit goes into status.o alone, so that a new commit rebuilds one file
COMMIT     := $(shell git describe --always --dirty --abbrev=40 2>/dev/null)
COMMIT_STAMP = $(BUILD)/.commit
$(COMMIT_STAMP): FORCE
	@mkdir -p $(BUILD)
	@echo '$(COMMIT)' | cmp -s - $@ || echo '$(COMMIT)' > $@
$(BUILD)/obj/status.o: $(COMMIT_STAMP)
$(BUILD)/obj/status.o: CPPFLAGS += -DSPH_GIT_COMMIT='"$(COMMIT)"'

$(LIBA): $(OBJ)
	rm -f $@
	ar rcs $@ $^

$(LIBSO): $(OBJ)
	$(CC) -shared -fopenmp $(SAN) -o $@ $^ $(LDLIBS)

# --- C tests ----------------------------------------------------------------
$(TEST_BIN): $(TEST_SRC) tests_c/helpers.h $(LIBA)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(filter-out -pedantic -std=c99,$(CFLAGS)) -std=gnu99 $(SAN) -Itests_c -o $@ $(TEST_SRC) $(LIBA) -lcriterion $(LDLIBS)

# the absorbing flume in C alone (tests_c/absorbing_flume.c); also the C
# side of make bench
$(FLUME_BIN): tests_c/absorbing_flume.c $(LIBA)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(SAN) -o $@ $< $(LIBA) $(LDLIBS)

test-c: $(TEST_BIN) $(FLUME_BIN)
	OMP_NUM_THREADS=1 $(TEST_BIN) --jobs 2
	$(FLUME_BIN) 2000 50 1

# one job per runner: with two, Criterion's runner itself leaks a 48-byte
# block, which LeakSanitizer reports; so two runners side by side, one for
# the longest test (the thread comparison, half the suite's time under ASan)
# and one for the rest
ASAN_RUN = OMP_NUM_THREADS=1 ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  build-asan/tests_c/run_tests --jobs 1
ASAN_LONG = sim/one_and_two_threads_give_identical_bits
check-asan:
	$(MAKE) -j2 BUILD=build-asan OPT=-O1 SAN="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all" build-asan/tests_c/run_tests
	@$(ASAN_RUN) --filter '$(ASAN_LONG)' > build-asan/long.log 2>&1 & long=$$!; \
	$(ASAN_RUN) --filter '!($(ASAN_LONG))'; rest=$$?; \
	wait $$long; l=$$?; cat build-asan/long.log; test $$rest = 0 && test $$l = 0

# its own build: the whole-run tests get 40 times their time limit (valgrind
# runs them tens of times slower)
check-valgrind:
	$(MAKE) BUILD=build-valgrind SAN="-DTEST_TIMEOUT_SCALE=40" build-valgrind/tests_c/run_tests
	OMP_NUM_THREADS=1 valgrind --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite \
	  --trace-children=yes --child-silent-after-fork=yes -q build-valgrind/tests_c/run_tests --jobs 1

# --- install ------------------------------------------------------------------
$(BUILD)/libsph.pc: libsph.pc.in
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@VERSION@|$(VERSION)|' $< > $@

install: lib $(BUILD)/libsph.pc
	install -d $(DESTDIR)$(PREFIX)/include/sph $(DESTDIR)$(PREFIX)/lib/pkgconfig
	install -m 644 include/sph/*.h $(DESTDIR)$(PREFIX)/include/sph/
	install -m 644 $(LIBA) $(DESTDIR)$(PREFIX)/lib/
	install -m 755 $(LIBSO) $(DESTDIR)$(PREFIX)/lib/
	install -m 644 $(BUILD)/libsph.pc $(DESTDIR)$(PREFIX)/lib/pkgconfig/

uninstall:
	rm -rf $(DESTDIR)$(PREFIX)/include/sph
	rm -f $(DESTDIR)$(PREFIX)/lib/libsph.a $(DESTDIR)$(PREFIX)/lib/libsph.so \
	  $(DESTDIR)$(PREFIX)/lib/pkgconfig/libsph.pc

check-install:
	@set -e; d=$$(mktemp -d); \
	$(MAKE) --no-print-directory install PREFIX=$$d BUILD=$$d/build >/dev/null; \
	PKG_CONFIG_PATH=$$d/lib/pkgconfig; export PKG_CONFIG_PATH; \
	$(CC) -std=c99 -Wall -Wextra -pedantic -o $$d/link_example tests_c/link_example.c \
	  $$(pkg-config --cflags --libs libsph); \
	LD_LIBRARY_PATH=$$d/lib $$d/link_example; \
	$(CC) -std=c99 -o $$d/link_static tests_c/link_example.c \
	  $$(pkg-config --cflags --static libsph) $$d/lib/libsph.a $$(pkg-config --libs --static libsph); \
	$$d/link_static; \
	rm -rf $$d; echo "check-install: OK (shared and static)"

# --- Python -----------------------------------------------------------------
# the stamp names PYDEPS, so that adding a package updates an existing .venv
DEPS_STAMP = $(VENV)/.deps-$(shell echo '$(PYDEPS)' | md5sum | cut -c1-8)
$(DEPS_STAMP):
	python3 -m venv $(VENV)
	$(PIP) install -q --upgrade pip
	$(PIP) install -q $(PYDEPS)
	touch $@

$(VENV)/.sphtank: $(DEPS_STAMP) $(LIBA) $(wildcard python/sphtank/*.py) $(wildcard cases/*.py) setup.py pyproject.toml VERSION
	SPHTANK_NATIVE=1 $(PIP) install -q --no-build-isolation --no-deps .
	touch $@

venv python: $(VENV)/.sphtank

test-py: $(VENV)/.sphtank
	$(PYTEST) -m "not slow" tests_py

test-extremes: $(VENV)/.sphtank
	$(PY) -m pytest -q -s tests_py/test_extremes.py

test-all: deps
	$(MAKE) --no-print-directory test-c
	$(MAKE) --no-print-directory $(VENV)/.sphtank
	HYPOTHESIS_PROFILE=long $(PYTEST) tests_py

test: deps
	$(MAKE) --no-print-directory test-c test-py

demo: deps
	$(MAKE) --no-print-directory run-demo

run-demo: $(VENV)/.sphtank
	$(VENV)/bin/sphtank run wave_flume --out out/wave_flume

# Sphinx builds from the installed package; -W: a public function without a
# numpydoc docstring, or with a parameter left undocumented, fails the build
DOCDEPS = sphinx numpydoc
DOCS_STAMP = $(VENV)/.docdeps-$(shell echo '$(DOCDEPS)' | md5sum | cut -c1-8)
$(DOCS_STAMP): $(DEPS_STAMP)
	$(PIP) install -q $(DOCDEPS)
	touch $@

docs: $(VENV)/.sphtank $(DOCS_STAMP)
	$(VENV)/bin/sphinx-build -W --keep-going -q -b html docs/api $(BUILD)/docs
	@echo "API reference: $(BUILD)/docs/index.html"

bench: $(VENV)/.sphtank
	$(PY) bench/bench.py

study: $(VENV)/.sphtank
	$(PY) bench/accuracy_cost.py

clean:
	rm -rf build build-asan out python/sphtank/_sphlib* python/*.egg-info *.egg-info
