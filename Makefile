# bacillaria: swimming by sliding in Stokes flow.
#
#   make            build build/bacillaria and build/libbacillaria.a
#   make run        install what is missing, build, run the default scene
#   make test       install what is missing, build, run every test
#   make check      the tests again under AddressSanitizer + UBSan (build-san/)
#   make bench      benchmarks (timings with their accuracy)
#   make fuzz       fuzz the scene-file and number parsers (FUZZ_SECONDS, 60)
#   make install PREFIX=/usr/local   library, headers, bacillaria.pc, program
#
# Layout: src/core (kernels, solvers) and src/model (colony, period) make the
# library; src/io and src/cli make the program. Objects go to $(BUILD)/.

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
CC        ?= gcc
PKGS      := openblas lapacke inih jansson ncursesw osmesa libpng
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
PKG_LIBS   = $(shell pkg-config --libs $(PKGS))
LDLIBS     = $(PKG_LIBS) -fopenmp -lpthread -lm

LIB_SRC   := $(wildcard src/core/*.c src/model/*.c)
APP_SRC   := $(wildcard src/io/*.c src/tui/*.c src/render/*.c)
CLI_SRC   := $(wildcard src/cli/*.c)
TEST_SRC  := $(wildcard tests/test_*.c)
LIB_OBJ   := $(LIB_SRC:%.c=$(BUILD)/%.o)
APP_OBJ   := $(APP_SRC:%.c=$(BUILD)/%.o)
CLI_OBJ   := $(CLI_SRC:%.c=$(BUILD)/%.o)
CLI_NOMAIN:= $(filter-out $(BUILD)/src/cli/main.o,$(CLI_OBJ))
TEST_BIN  := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%) $(BUILD)/tests/test_library
HEADERS   := $(wildcard src/core/*.h src/model/*.h)

.PHONY: all deps run test test-run check tsan bench bench-map fuzz install clean

all: $(BUILD)/bacillaria $(BUILD)/libbacillaria.a

deps:
	@scripts/install-deps

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(PKG_CFLAGS) -c $< -o $@

$(BUILD)/libbacillaria.a: $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(BUILD)/bacillaria: $(CLI_OBJ) $(APP_OBJ) $(BUILD)/libbacillaria.a
	$(CC) $(ALL_CFLAGS) -o $@ $(CLI_OBJ) $(APP_OBJ) $(BUILD)/libbacillaria.a $(LDFLAGS) $(LDLIBS)

$(BUILD)/tests/%: tests/%.c $(APP_OBJ) $(CLI_NOMAIN) $(BUILD)/libbacillaria.a
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(PKG_CFLAGS) -o $@ $< $(APP_OBJ) $(CLI_NOMAIN) \
	    $(BUILD)/libbacillaria.a $(LDFLAGS) $(LDLIBS) $(shell pkg-config --libs $(TEST_PKGS))

# The library as another program sees it: installed into $(BUILD)/stage and
# compiled against with pkg-config alone (tests/lib_consumer.c).
STAGE := $(abspath $(BUILD))/stage
$(BUILD)/tests/test_library: tests/lib_consumer.c $(BUILD)/libbacillaria.a $(HEADERS)
	@$(MAKE) --no-print-directory install PREFIX=$(STAGE) >/dev/null
	@mkdir -p $(dir $@)
	$(CC) -std=c11 $(OPT) $(WARN) $(CFLAGS) -o $@ $< $(LDFLAGS) \
	  $$(PKG_CONFIG_PATH=$(STAGE)/lib/pkgconfig pkg-config --cflags --libs --static bacillaria cmocka)

# In a terminal the explorer; otherwise (a pipe, CI) the default scene's summary.
run: deps
	@$(MAKE) --no-print-directory all
	@if [ -t 0 ] && [ -t 1 ]; then $(BUILD)/bacillaria tui; else $(BUILD)/bacillaria run; fi

# Tests run from the project root (they read tests/data and run the program).
test: deps
	@$(MAKE) --no-print-directory all $(TEST_BIN)
	@if command -v mpicc >/dev/null 2>&1; then $(MAKE) --no-print-directory MPI=1 build-mpi/bacillaria; fi
	@$(MAKE) --no-print-directory test-run

test-run:
	@rm -f $(BUILD)/tests/*.log $(BUILD)/tests/*.rc; for t in $(TEST_BIN); do \
	  echo "== $$t"; ( BAC_BIN=$(BUILD)/bacillaria $$t; echo $$? > $$t.rc ) 2>&1 | tee $$t.log; \
	  done; scripts/test-summary $(TEST_BIN)

# Mesa (OSMesa) never frees a few blocks of its own: tests/lsan.supp names
# them; leaks from our code are still reported.
check: deps
	@LSAN_OPTIONS=suppressions=$(abspath tests/lsan.supp) \
	  $(MAKE) --no-print-directory BUILD=build-san OPT=-O1 \
	  CFLAGS="-g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
	  LDFLAGS="-fsanitize=address,undefined" test

# The worker and UI threads of the explorer under ThreadSanitizer.
tsan: deps
	@$(MAKE) --no-print-directory BUILD=build-tsan OPT=-O1 \
	  CFLAGS="-g -fsanitize=thread" LDFLAGS="-fsanitize=thread" build-tsan/tests/test_tui_threads
	TSAN_OPTIONS=halt_on_error=1 build-tsan/tests/test_tui_threads

bench:
	@scripts/install-deps --figures
	@$(MAKE) --no-print-directory all
	$(BUILD)/bacillaria bench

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
	  -fopenmp -Isrc tests/fuzz_scene.c $(LIB_SRC) src/io/scene_file.c \
	  $$(pkg-config --cflags --libs $(PKGS)) -lm -o $(BUILD)/fuzz/fuzz_scene
	cp -r tests/fuzz_corpus $(BUILD)/fuzz/corpus 2>/dev/null || mkdir -p $(BUILD)/fuzz/corpus
	$(BUILD)/fuzz/fuzz_scene -max_total_time=$(FUZZ_SECONDS) $(BUILD)/fuzz/corpus

install: all
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/lib/pkgconfig \
	  $(DESTDIR)$(PREFIX)/include/bacillaria/core $(DESTDIR)$(PREFIX)/include/bacillaria/model
	install -m 755 $(BUILD)/bacillaria $(DESTDIR)$(PREFIX)/bin/
	install -m 644 $(BUILD)/libbacillaria.a $(DESTDIR)$(PREFIX)/lib/
	install -m 644 src/bacillaria.h $(DESTDIR)$(PREFIX)/include/bacillaria/
	install -m 644 $(wildcard src/core/*.h) $(DESTDIR)$(PREFIX)/include/bacillaria/core/
	install -m 644 $(wildcard src/model/*.h) $(DESTDIR)$(PREFIX)/include/bacillaria/model/
	printf '%s\n' 'prefix=$(PREFIX)' 'libdir=$${prefix}/lib' \
	  'includedir=$${prefix}/include' '' 'Name: bacillaria' \
	  'Description: swimming by sliding in Stokes flow (rigid multiblob core)' \
	  'Version: $(VERSION)' 'Requires.private: openblas lapacke' \
	  'Cflags: -I$${includedir}/bacillaria -fopenmp' 'Libs: -L$${libdir} -lbacillaria' \
	  'Libs.private: -fopenmp -lm' > $(DESTDIR)$(PREFIX)/lib/pkgconfig/bacillaria.pc

clean:
	rm -rf build build-san build-tsan build-mpi

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
