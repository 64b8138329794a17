# bacillaria: swimming by sliding in Stokes flow.
#
#   make            build build/bacillaria, build/libbacillaria.a and
#                   build/libbacillaria.so (SHARED=0: without the .so)
#   make run        install what is missing, build, run the default scene
#   make test       install what is missing, build, run every test
#   make test T=test_core          one test program (or several: T="a b"),
#                                  building only what it needs
#   make test-fast  the fast tier, for the edit loop (under a minute)
#   make test-docs  every command the README and docs/ print, run and compared
#   make check      the tests again under AddressSanitizer + UBSan (build-san/)
#   make tsan       the explorer's threads under ThreadSanitizer (build-tsan/)
#   make bench      benchmarks (timings with their accuracy)
#   make bench-startup  whole-process times of --version, run, render
#   make bench-gait the gait search of issue 15 (29 parameters, standard; ~3 min)
#   make fuzz       fuzz the scene-file and number parsers (FUZZ_SECONDS, 60)
#   make install PREFIX=/usr/local   program, libraries (static and shared),
#                   headers, bacillaria.pc, the Python module (where PYTHON,
#                   /usr/bin/python3, looks), shaders and assets
#
# Layout: src/core (kernels, solvers), src/model (the scene, the kinds'
# interfaces and registries), src/kinds (the bodies and sliding laws),
# src/period (a period's analyses), src/flow (the flow field) and src/study
# (studies over many periods) make the library; src/io, src/tui, src/cli (the
# option tables and what commands share) and src/cmd (the commands and main.c)
# make the program; src/render (OSMesa,
# OpenGL, FreeType) makes the renderer module $(BUILD)/bacillaria-render.so,
# which the program loads only when it draws (src/render/load.c, the one
# render file in the program). Objects go to $(BUILD)/. docs/hacking.md
# explains the targets and the test tiers.
# The shared library (the library's folders and io, for Python's ctypes: python/) is
# made from position-independent objects of its own in $(BUILD)/pic/.

VERSION   := 0.1.0
# make MPI=1: the OpenMPI build (mpicc, -DBAC_MPI) in build-mpi/, where
# `mpirun -n P build-mpi/bacillaria sweep ...` spreads rows over the ranks.
ifeq ($(MPI),1)
CC        := mpicc
BUILD     ?= build-mpi
MPI_FLAGS := -DBAC_MPI
endif
BUILD     ?= build
PREFIX    ?= /usr/local
# SHARED=1 (the default): build and install libbacillaria.so and the Python
# module, and test them (test_python, test_install). make check sets 0: a
# sanitized .so cannot be loaded into an unsanitized python3.
SHARED    ?= 1
SO_MAJOR  := 0
CC        ?= gcc
PKGS      := openblas lapacke inih jansson ncursesw osmesa libpng freetype2 nlopt gsl
# What the program links: all but the renderer module's (MOD_PKGS).
MOD_PKGS  := osmesa freetype2
PROG_PKGS := $(filter-out $(MOD_PKGS),$(PKGS))
TEST_PKGS := cmocka
GIT_REV   := $(shell git rev-parse --short HEAD 2>/dev/null || echo unknown)

WARN      := -Wall -Wextra
ifeq ($(WERROR),1)
WARN      += -Werror
endif
OPT       ?= -O2
CFLAGS    ?= -g
# The project's own flags; CFLAGS (e.g. sanitizers, from `make check`) adds.
# -fno-math-errno -fno-trapping-math let GCC vectorise the kernel loops (CG
# products 1.4x faster); IEEE results are unchanged (this is not fast-math).
ALL_CFLAGS = -std=c11 $(OPT) $(WARN) -fopenmp -fno-math-errno -fno-trapping-math -D_POSIX_C_SOURCE=200809L \
             -DBAC_VERSION='"$(VERSION)"' -DBAC_GIT='"$(GIT_REV)"' -Isrc -MMD -MP $(MPI_FLAGS) $(CFLAGS)
# Recursive (=) so pkg-config runs after `make deps` installed the packages.
PKG_CFLAGS = $(shell pkg-config --cflags $(PKGS))
PKG_LIBS   = $(shell pkg-config --libs $(PROG_PKGS))
LDLIBS     = $(PKG_LIBS) -fopenmp -lpthread -lm

LIB_DIRS  := core model kinds period flow evolve study
LIB_SRC   := $(wildcard $(LIB_DIRS:%=src/%/*.c))
# src/api (the flat entry for foreign callers) links with src/io.
IO_SRC    := $(wildcard src/io/*.c src/api/*.c)
RENDER_SRC:= $(wildcard src/render/*.c)
TUI_SRC   := $(wildcard src/tui/*.c)
APP_SRC   := $(IO_SRC) $(TUI_SRC) src/render/load.c
CLI_SRC   := $(wildcard src/cli/*.c src/cmd/*.c)
LIB_OBJ   := $(LIB_SRC:%.c=$(BUILD)/%.o)
APP_OBJ   := $(APP_SRC:%.c=$(BUILD)/%.o)
CLI_OBJ   := $(CLI_SRC:%.c=$(BUILD)/%.o)
HEADERS   := $(wildcard $(LIB_DIRS:%=src/%/*.h)) src/api/api.h
# The shared library: the library's folders and io (bac_api_run, src/api/api.h), what
# those link, and nothing of the terminal or GL.
SO        := $(BUILD)/libbacillaria.so
PIC_OBJ   := $(addprefix $(BUILD)/pic/,$(LIB_SRC:.c=.o) $(IO_SRC:.c=.o))
SO_PKGS   := openblas lapacke jansson inih libpng nlopt gsl
PY_SRC    := $(wildcard python/bacillaria/*.py)
# The renderer module (src/render/module.h): src/render but load.c, built
# position-independent with hidden visibility (it exports bac_render_module
# alone) and linked with OSMesa and FreeType; what it calls of the library
# and io it takes from the program, which is linked from the objects (not
# the archive, so every one is there) and exports its bac_* symbols.
# Installed as PREFIX/lib/bacillaria/bacillaria-render.so.
MODULE    := $(BUILD)/bacillaria-render.so
MOD_OBJ   := $(addprefix $(BUILD)/pic/,$(filter-out src/render/load.o,$(RENDER_SRC:.c=.o)))

# Tests: every tests/test_NAME.c is one program, $(BUILD)/tests/test_NAME.
# What a test links follows from what it includes (docs/hacking.md):
#   lib     (the default, for any new test file) build/libbacillaria.a only,
#           with BLAS/LAPACKE, jansson and cmocka: no ncurses, no GL. Tests
#           that only run the program (test_golden, test_sweep, test_tui_e2e)
#           are lib tests too; they need the program, which is built for them.
#   io      + the src/io and src/api objects (inih, jansson, libpng)
#   render  + src/render and src/io (OSMesa, libpng)
#   tui     + src/tui, src/render and src/io (ncurses)
#   cli     + src/cli and src/cmd without main.c, and all of the above
# Each layer is an archive, so a test pulls only the objects it calls. Every
# test compiles with all the packages' -I and -D flags (as the program does:
# ncursesw's -D_DEFAULT_SOURCE is what gives some tests M_PI); only what it
# links differs.
TEST_IO     := test_scene test_cli test_sliding_file test_vtk test_api test_evolve_scene
TEST_RENDER := test_render test_render3d
TEST_TUI    := test_tui_keys test_tui_threads test_tui_evolve
TEST_CLI    := test_cli_opts
# Script tests: every tests/test_NAME.sh runs as $(BUILD)/tests/test_NAME,
# a wrapper made below (test_python: pytest on python/tests against the .so;
# test_install: an install into a temporary prefix, used from another
# folder). They print cmocka's summary lines, so test-summary counts them.
# They need the shared library, so SHARED=0 (make check) leaves them out.
TEST_SCRIPTS:= $(patsubst tests/%.sh,%,$(wildcard tests/test_*.sh))
TEST_NAMES  := $(patsubst tests/%.c,%,$(wildcard tests/test_*.c)) test_library $(TEST_SCRIPTS)
# Tests that run the program ($BAC_BIN) need it built first; test_sweep also
# runs the MPI build when mpicc is there.
TEST_RUNBIN := $(patsubst tests/%,%,$(basename $(shell grep -l BAC_BIN tests/test_*.c tests/test_*.sh 2>/dev/null)))
TEST_RUNMPI := $(patsubst tests/%.c,%,$(shell grep -l build-mpi tests/test_*.c 2>/dev/null))

# The fast tier, for the edit loop (make test-fast): the programs that take
# under a second each. Measured by `make test WERROR=1` on this machine (2
# vCPU AMD EPYC; 2026-12-21, a helper's build running beside it), seconds:
#   fast:  test_anchored 0.3, test_api 0.1, test_cg 0.4, test_cli_opts 0.0,
#          test_constraint 0.0, test_core 0.2, test_flow 0.1, test_forces 0.0,
#          test_gait 0.1, test_instant 0.0, test_library 0.0, test_live 0.0,
#          test_mobility 0.1, test_period 0.4, test_quantities 0.3, test_rft
#          0.0, test_scene 0.0, test_sliding_file 0.3, test_stability 0.2,
#          test_sweep_api 0.1, test_tui_keys 0.1, test_tui_threads 0.5,
#          test_vtk 0.1, test_wall 0.1, test_kind_params 0.1 (3.5 s together)
#   slow:  test_cli 27.3, test_tui_e2e 20.0, test_outdir 12.6, test_docs 10.5,
#          test_render 7.9, test_sweep 6.7, test_optimize 5.5, test_body 4.7,
#          test_memory 4.5, test_python 3.9, test_golden 3.3, test_calibrate
#          2.8, test_flagellum 2.8, test_checks 2.3, test_install 0.9,
#          test_gait_search 0.7, test_units 0.5, test_startup 0.4,
#          test_estimate 0.3, test_order 0.3 (test_outdir, test_memory and
#          test_estimate run the program under limits or kill it: not for the
#          edit loop; test_checks runs the architecture checks on made trees,
#          test_startup looks at what the program loads)
# The whole run was 121 s of tests (390 cases passed), 2026-12-21.
TEST_FAST   := test_anchored test_api test_cg test_cli_opts test_constraint test_core \
               test_flow test_forces test_gait test_instant test_library test_live \
               test_mobility test_period test_quantities test_rft test_scene \
               test_sliding_file test_stability test_sweep_api test_tui_keys \
               test_tui_threads test_vtk test_wall test_kind_params test_periods
# A time limit per test program, so a hang fails with a line naming it
# instead of stalling. The slowest program took 27.3 s (test_cli, with its
# full-disk, movie, gait and gnuplot cases; the times above; 40.7 to 48.9 s
# in earlier runs) and up to 175 s under a load average of 13; 300 s is six
# times the slowest unloaded time and above the loaded one. make
# check multiplies it by 4 (the sanitizers: 244 s for all the tests loaded,
# 2026-12-15).
TEST_TIMEOUT ?= 300

T ?= $(TEST_NAMES)
ifneq ($(SHARED),1)
override T := $(filter-out $(TEST_SCRIPTS),$(T))
endif
TEST_BIN  := $(addprefix $(BUILD)/tests/,$(T))

A_LIB     := $(BUILD)/libbacillaria.a
A_IO      := $(BUILD)/libbac_io.a
A_RENDER  := $(BUILD)/libbac_render.a
A_TUI     := $(BUILD)/libbac_tui.a
test_kind  = $(if $(filter $(1),$(TEST_CLI)),cli,$(if $(filter $(1),$(TEST_TUI)),tui,$(if $(filter $(1),$(TEST_RENDER)),render,$(if $(filter $(1),$(TEST_IO)),io,lib))))
LINK_lib    = $(A_LIB)
LINK_io     = $(A_IO) $(A_LIB)
LINK_render = $(A_RENDER) $(A_IO) $(A_LIB)
LINK_tui    = $(A_TUI) $(A_RENDER) $(A_IO) $(A_LIB)
LINK_cli    = $(filter-out $(BUILD)/src/cmd/main.o,$(CLI_OBJ)) $(LINK_tui)
TPKGS_lib    := openblas lapacke jansson nlopt gsl cmocka
TPKGS_io     := $(TPKGS_lib) inih libpng
TPKGS_render := $(TPKGS_io) osmesa freetype2
TPKGS_tui    := $(PKGS) cmocka
TPKGS_cli    := $(TPKGS_tui)
# Packages one test alone needs (its own reference reader, not the program's):
# test_vtk reads the VTK files back with expat.
TPKGS_EXTRA_test_vtk := expat

.PHONY: all deps run test test-fast test-docs test-run test-links check tsan bench bench-gait bench-map bench-startup fuzz install clean

all: $(BUILD)/bacillaria $(MODULE) $(BUILD)/libbacillaria.a $(if $(filter 1,$(SHARED)),$(SO))

deps:
	@scripts/install-deps

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(PKG_CFLAGS) -c $< -o $@

$(BUILD)/pic/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(PKG_CFLAGS) -fPIC -c $< -o $@

# soname libbacillaria.so.0: `make install` puts the file under its full
# version with the .so.0 and .so links; --no-undefined: every symbol is
# resolved here, so a foreign caller cannot meet a missing one at run time.
$(SO): $(PIC_OBJ)
	$(CC) -shared -Wl,-soname,libbacillaria.so.$(SO_MAJOR) -Wl,--no-undefined -o $@ $^ \
	  $(LDFLAGS) $$(pkg-config --libs $(SO_PKGS)) -fopenmp -lpthread -lm

$(BUILD)/libbacillaria.a: $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

# The module comes with the program (order-only: a new module does not
# relink the program), so whatever runs the program can draw.
$(BUILD)/bacillaria: $(CLI_OBJ) $(APP_OBJ) $(LIB_OBJ) | $(MODULE)
	$(CC) $(ALL_CFLAGS) -o $@ $(CLI_OBJ) $(APP_OBJ) $(LIB_OBJ) \
	  -Wl,--export-dynamic-symbol='bac_*' $(LDFLAGS) $(LDLIBS)

$(MOD_OBJ): ALL_CFLAGS += -fvisibility=hidden
$(MODULE): $(MOD_OBJ)
	$(CC) -shared -o $@ $^ $(LDFLAGS) $$(pkg-config --libs $(MOD_PKGS)) -lm

$(A_IO): $(IO_SRC:%.c=$(BUILD)/%.o)
$(A_RENDER): $(RENDER_SRC:%.c=$(BUILD)/%.o)
$(A_TUI): $(TUI_SRC:%.c=$(BUILD)/%.o)
$(A_IO) $(A_RENDER) $(A_TUI):
	@rm -f $@
	ar rcs $@ $^

.SECONDEXPANSION:
$(BUILD)/tests/test_%: tests/test_%.c $$(LINK_$$(call test_kind,test_$$*))
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(PKG_CFLAGS) $(if $(TPKGS_EXTRA_test_$*),$$(pkg-config --cflags $(TPKGS_EXTRA_test_$*))) -o $@ $< \
	    $(LINK_$(call test_kind,test_$*)) $(LDFLAGS) \
	    $$(pkg-config --libs $(TPKGS_$(call test_kind,test_$*)) $(TPKGS_EXTRA_test_$*)) -fopenmp -lpthread -lm

# The library as another program sees it: installed into $(BUILD)/stage and
# compiled against with pkg-config alone (tests/lib_consumer.c).
STAGE := $(abspath $(BUILD))/stage
# SHARED=0: the stage has the static library alone, which pkg-config --static
# then links (with the .so beside it the linker would take the .so).
# (The program too, so that this sub-make's `all` finds it made rather than
# linking it while the outer make does.)
$(BUILD)/tests/test_library: tests/lib_consumer.c $(BUILD)/libbacillaria.a $(BUILD)/bacillaria $(HEADERS)
	@$(MAKE) --no-print-directory install PREFIX=$(STAGE) SHARED=0 >/dev/null
	@mkdir -p $(dir $@)
	$(CC) -std=c11 $(OPT) $(WARN) $(CFLAGS) -o $@ $< $(LDFLAGS) \
	  $$(PKG_CONFIG_PATH=$(STAGE)/lib/pkgconfig pkg-config --cflags --libs --static bacillaria cmocka)

# The script tests' wrappers: the script with what it tests in its
# environment. test_python: the .so of this build (BACILLARIA_LIB);
# test_install: a prefix installed now (BAC_PREFIX), from a clean one, and
# PREFIX=/usr/local installed into a DESTDIR (BAC_DESTDIR: where the module
# goes for /usr/local, without writing to /usr/local).
INSTALL_T := $(abspath $(BUILD))/prefix
INSTALL_D := $(abspath $(BUILD))/destdir
$(BUILD)/tests/test_python: tests/test_python.sh $(SO) $(PY_SRC)
	@mkdir -p $(dir $@)
	@printf '#!/bin/sh\nBACILLARIA_LIB=%s exec sh %s "$$@"\n' $(abspath $(SO)) $(abspath $<) > $@
	@chmod +x $@
$(BUILD)/tests/test_install: tests/test_install.sh $(BUILD)/bacillaria $(MODULE) $(BUILD)/libbacillaria.a \
    $(SO) $(PY_SRC) $(HEADERS) scripts/python-site $(wildcard shaders/* assets/* assets/*/*)
	@mkdir -p $(dir $@)
	@rm -rf $(INSTALL_T) $(INSTALL_D)
	@$(MAKE) --no-print-directory install PREFIX=$(INSTALL_T) >/dev/null
	@$(MAKE) --no-print-directory install PREFIX=/usr/local DESTDIR=$(INSTALL_D) >/dev/null
	@printf '#!/bin/sh\nBAC_PREFIX=%s BAC_DESTDIR=%s exec sh %s "$$@"\n' $(INSTALL_T) $(INSTALL_D) \
	  $(abspath $<) > $@
	@chmod +x $@

# test_docs: the manual's examples (scripts/doc-test) against this build's
# program and shared library (BAC_DOC_BUILD); it depends on the docs, so an
# edited page runs again.
$(BUILD)/tests/test_docs: tests/test_docs.sh scripts/doc-test $(BUILD)/bacillaria $(SO) $(PY_SRC) \
    README.md $(wildcard docs/*.md)
	@mkdir -p $(dir $@)
	@printf '#!/bin/sh\nBAC_DOC_BUILD=%s exec sh %s "$$@"\n' $(abspath $(BUILD)) $(abspath $<) > $@
	@chmod +x $@

# In a terminal the explorer; otherwise (a pipe, CI) the default scene's summary.
run: deps
	@$(MAKE) --no-print-directory all
	@if [ -t 0 ] && [ -t 1 ]; then $(BUILD)/bacillaria tui; else $(BUILD)/bacillaria run; fi

# Tests run from the project root (they read tests/data and run the program).
# T=NAME runs one program (or a list), building only what it needs.
test: deps
	@$(if $(filter-out $(TEST_NAMES),$(T)),echo "make test: T=$(filter-out $(TEST_NAMES),$(T)): no such test program (tests/test_*.c)" >&2; exit 2)
	@$(MAKE) --no-print-directory $(TEST_BIN) \
	  $(if $(filter $(TEST_RUNBIN),$(T)),$(BUILD)/bacillaria) \
	  $(if $(filter test_library,$(T)),$(BUILD)/libbacillaria.a)
	@# the MPI program always in build-mpi and without the caller's sanitizer flags
	@# (make check's BUILD and CFLAGS would otherwise reach this sub-make)
	@if [ -n "$(filter $(TEST_RUNMPI),$(T))" ] && command -v mpicc >/dev/null 2>&1; then \
	  $(MAKE) --no-print-directory MPI=1 BUILD=build-mpi CFLAGS=-g LDFLAGS= build-mpi/bacillaria; fi
	@$(MAKE) --no-print-directory test-links
	@scripts/check-links
	@scripts/check-includes
	@scripts/check-layers
	@scripts/check-functions
	@sh tests/check_kind_names.sh && scripts/check-kind-names
	@$(MAKE) --no-print-directory test-run

test-fast:
	@$(MAKE) --no-print-directory test T="$(TEST_FAST)"

# Every command and Python example the README and docs/ print, run and
# compared (part of make test too).
test-docs:
	@$(MAKE) --no-print-directory test T=test_docs

# Each program runs under `timeout`; test-summary names one that timed out.
test-run:
	@rm -f $(BUILD)/tests/*.log $(BUILD)/tests/*.rc $(BUILD)/tests/*.sec; for t in $(TEST_BIN); do \
	  echo "== $$t"; s=$$(date +%s%N); \
	  ( BAC_BIN=$(BUILD)/bacillaria timeout -k 10 $(TEST_TIMEOUT) $$t; echo $$? > $$t.rc ) 2>&1 | tee $$t.log; \
	  e=$$(date +%s%N); awk "BEGIN { printf \"%.1f\n\", ($$e - $$s) / 1e9 }" > $$t.sec; \
	  echo "-- $$t: $$(cat $$t.sec) s"; \
	  done; TEST_TIMEOUT=$(TEST_TIMEOUT) scripts/test-summary $(TEST_BIN)

# The library's tests must not contain the terminal or the renderer: no
# ncurses or GL in what they link (readelf) or in their symbols (nm).
test-links:
	@scripts/check-test-links $(addprefix $(BUILD)/tests/,$(filter $(T), \
	  $(filter-out $(TEST_IO) $(TEST_RENDER) $(TEST_TUI) $(TEST_CLI) $(TEST_SCRIPTS),$(TEST_NAMES))))

# Mesa (OSMesa) never frees a few blocks of its own: tests/lsan.supp names
# them (print_suppressions=0: a program whose stderr a test reads says
# nothing of them); leaks from our code are still reported. SHARED=0: no .so, and so no
# test_python or test_install (python3 cannot load a sanitized library
# without preloading the sanitizers' runtime); the code they call is the
# same as the library tests' and test_cli's.
check: deps
	@LSAN_OPTIONS=suppressions=$(abspath tests/lsan.supp):print_suppressions=0 \
	  $(MAKE) --no-print-directory BUILD=build-san OPT=-O1 SHARED=0 \
	  CFLAGS="-g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
	  LDFLAGS="-fsanitize=address,undefined" TEST_TIMEOUT=$$(( $(TEST_TIMEOUT) * 4 )) test

# The worker and UI threads of the explorer under ThreadSanitizer.
tsan: deps
	@$(MAKE) --no-print-directory BUILD=build-tsan OPT=-O1 \
	  CFLAGS="-g -fsanitize=thread" LDFLAGS="-fsanitize=thread" build-tsan/tests/test_tui_threads
	TSAN_OPTIONS=halt_on_error=1 build-tsan/tests/test_tui_threads

bench:
	@scripts/install-deps --figures
	@$(MAKE) --no-print-directory all
	$(BUILD)/bacillaria bench

# The whole-process time of --version, the 10-rod run and a one-frame
# render, 50 runs each (scripts/bench-startup; docs/hacking.md "Building").
bench-startup:
	@$(MAKE) --no-print-directory all
	scripts/bench-startup $(BUILD)/bacillaria

# Issue 15's gait search: 29 parameters at standard quality (about 3
# minutes on 2 cores; the target is under 15).
bench-gait:
	@scripts/install-deps --figures
	@$(MAKE) --no-print-directory all
	$(BUILD)/bacillaria bench --gait --out bench-out

# The eta_max map of issue 6 at standard quality (about 20 minutes on 2
# cores): its time against a dense N_lambda grid's. Resumes after a kill.
bench-map:
	@scripts/install-deps
	@$(MAKE) --no-print-directory all
	BIN=$(BUILD)/bacillaria scripts/bench-map bench-map-out

FUZZ_SECONDS ?= 60
fuzz:
	@scripts/install-deps --fuzz
	@mkdir -p $(BUILD)/fuzz
	clang -g -O1 -fsanitize=fuzzer,address,undefined -std=c11 -D_POSIX_C_SOURCE=200809L \
	  -fopenmp -Isrc tests/fuzz_scene.c $(LIB_SRC) src/io/scene_file.c src/io/sliding_file.c src/io/text.c \
	  src/io/run_opts.c src/io/units.c \
	  $$(pkg-config --cflags --libs $(PKGS)) -lm -o $(BUILD)/fuzz/fuzz_scene
	cp -r tests/fuzz_corpus $(BUILD)/fuzz/corpus 2>/dev/null || mkdir -p $(BUILD)/fuzz/corpus
	$(BUILD)/fuzz/fuzz_scene -max_total_time=$(FUZZ_SECONDS) $(BUILD)/fuzz/corpus

# The program finds PREFIX/share/bacillaria from its own place
# (src/io/datapath.h). The Python module goes where the interpreter looks:
# scripts/python-site asks PYTHON (Debian's /usr/bin/python3 unless given)
# for its site folders and takes the one under PREFIX/lib (/usr/local:
# /usr/local/lib/python3.X/dist-packages; /usr: /usr/lib/python3/
# dist-packages; ~/.local: the user's site; a virtualenv's folder: its
# site-packages); for any other prefix PREFIX/lib/python3.X/site-packages,
# which PYTHONPATH must then name (install says so; docs/library.md). Its
# _install.py holds the way from the module to PREFIX/lib (relative, so
# a prefix moved whole or installed with DESTDIR still finds its library).
PYTHON ?= /usr/bin/python3
SHARE   = $(DESTDIR)$(PREFIX)/share/bacillaria
PYSITE  = $(shell $(PYTHON) scripts/python-site '$(PREFIX)' 2>/dev/null)
PYDIR   = $(word 1,$(PYSITE))
install: all
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/lib/pkgconfig \
	  $(LIB_DIRS:%=$(DESTDIR)$(PREFIX)/include/bacillaria/%) \
	  $(DESTDIR)$(PREFIX)/include/bacillaria/api
	install -m 755 $(BUILD)/bacillaria $(DESTDIR)$(PREFIX)/bin/
	install -d $(DESTDIR)$(PREFIX)/lib/bacillaria
	install -m 755 $(MODULE) $(DESTDIR)$(PREFIX)/lib/bacillaria/
	install -m 644 $(BUILD)/libbacillaria.a $(DESTDIR)$(PREFIX)/lib/
	install -m 644 src/bacillaria.h $(DESTDIR)$(PREFIX)/include/bacillaria/
	for d in $(LIB_DIRS); do install -m 644 src/$$d/*.h $(DESTDIR)$(PREFIX)/include/bacillaria/$$d/ || exit 1; done
	install -m 644 src/api/api.h $(DESTDIR)$(PREFIX)/include/bacillaria/api/
	find shaders assets -type f | while read -r f; do \
	  install -D -m 644 "$$f" "$(SHARE)/$$f" || exit 1; done
ifeq ($(SHARED),1)
	install -m 755 $(SO) $(DESTDIR)$(PREFIX)/lib/libbacillaria.so.$(VERSION)
	ln -sf libbacillaria.so.$(VERSION) $(DESTDIR)$(PREFIX)/lib/libbacillaria.so.$(SO_MAJOR)
	ln -sf libbacillaria.so.$(SO_MAJOR) $(DESTDIR)$(PREFIX)/lib/libbacillaria.so
	@[ -n "$(PYDIR)" ] || { echo "make install: $(PYTHON) cannot say where Python modules go (set PYTHON=...)" >&2; exit 2; }
	install -d $(DESTDIR)$(PYDIR)/bacillaria
	install -m 644 $(PY_SRC) $(DESTDIR)$(PYDIR)/bacillaria/
	printf '%s\n' '# written by make install: the way from this folder to PREFIX/lib' \
	  "LIBDIR = '$$($(PYTHON) -c 'import os, sys; print(os.path.relpath(sys.argv[1], sys.argv[2]))' \
	    '$(PREFIX)/lib' '$(PYDIR)/bacillaria')'" > $(DESTDIR)$(PYDIR)/bacillaria/_install.py
endif
	printf '%s\n' 'prefix=$(PREFIX)' 'libdir=$${prefix}/lib' \
	  'includedir=$${prefix}/include' '' 'Name: bacillaria' \
	  'Description: swimming by sliding in Stokes flow (rigid multiblob core)' \
	  'Version: $(VERSION)' 'Requires.private: openblas lapacke nlopt gsl' \
	  'Cflags: -I$${includedir}/bacillaria -fopenmp' 'Libs: -L$${libdir} -lbacillaria' \
	  'Libs.private: -fopenmp -lm' > $(DESTDIR)$(PREFIX)/lib/pkgconfig/bacillaria.pc
ifeq ($(SHARED),1)
	@echo "python module: $(PYDIR)/bacillaria$(if $(filter PYTHONPATH,$(PYSITE)), ($(PYTHON) does not look there: set PYTHONPATH=$(PYDIR)), (where $(PYTHON) looks))"
endif

clean:
	rm -rf build build-san build-tsan build-mpi

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
