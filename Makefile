# msspice: make | make demo | make check | make bench | make install PREFIX=...
CC      ?= gcc
CFLAGS  ?= -O2 -g
# Flags the build needs whatever CFLAGS the command line sets:
MS_CFLAGS = -std=c11 -D_GNU_SOURCE -Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers -fopenmp -fPIC -I/usr/include/suitesparse
MUMPS   = -lzmumps_seq -ldmumps_seq
# LAPACK, BLAS, ARPACK, MUMPS and CHOLMOD (NUM_LIBS): the library links them; the command opens them
# on the first FEA, BEM or reduced-basis solve, through msspice-numeric.so beside it (util/numlib.h),
# so that its start loads and relocates 13 libraries, not 33
NUM_LIBS = -lcholmod -larpack $(MUMPS) -llapack -lblas
BIN_LIBS = -lnlopt -lgsl -lklu -lamd -lcolamd -lbtf -lsuitesparseconfig -ldl -lm -fopenmp
LDLIBS  += -lnlopt -lgsl -lklu -lcholmod -lamd -lcolamd -lbtf -lsuitesparseconfig -larpack $(MUMPS) -llapack -lblas -ldl -lm -fopenmp
# the one C++ file, the shim to pagmo (analyses/pagmo.cpp), with the C compiler's C++ sibling: its own
# shared object, msspice-pagmo.so beside the program, opened by the first search that uses it
# (analyses/pagmo.h), so that no other run loads pagmo and the C++ library or runs their initialisation
CXX     = $(if $(findstring clang,$(CC)),clang++,g++)
PAGMO_LIBS = -lpagmo -lstdc++
# pagmo's headers free Eigen storage its library allocated: Eigen must take malloc as aligned, as the
# library does (glibc's 16 bytes), also under AddressSanitizer, where it would not by default
MS_CXXFLAGS = -std=c++17 -fPIC -Wall -Wextra -Wno-unused-parameter -I/usr/include/eigen3 -DEIGEN_MALLOC_ALREADY_ALIGNED=1
# assert()s (the stamps, the topology, the expressions) are checked in the
# sanitized builds (SAN set: the sanitized suite, the fuzzers), not in the
# command a user runs
MS_CFLAGS += $(if $(SAN),,-DNDEBUG)
# WERROR=1 (.ci/run): a warning of the compiler fails the build
ifeq ($(WERROR),1)
MS_CFLAGS += -Werror
MS_CXXFLAGS += -Werror
endif
PREFIX  ?= /usr/local
# make MPI=1: the build with Open MPI (mpicc; mpirun -n N msspice run spreads variants over ranks), in build-mpi
ifeq ($(MPI),1)
CC      = mpicc
BUILD   ?= build-mpi
MS_CFLAGS += -DMS_MPI
# MUMPS's sequential library defines MPI_Init and three more: Open MPI's come first
MUMPS   = -lmpi -lzmumps_seq -ldmumps_seq
endif
BUILD   ?= build
SAN     ?=
VERSION = $(shell sed -n 's/^#define MSSPICE_VERSION "\(.*\)"/\1/p' lib/msspice.h)

PARSER_GEN = $(BUILD)/gen/grammar.c $(BUILD)/gen/lexer.c
# Folders depend one way: util <- io, parser, core, field; io <- fea; core, fea, io, field <- elements;
# parser, core, io, elements <- analyses <- elab <- study (the planning and running of a study's
# variants) <- lib (the C library's API); everything <- app.
SRC = $(filter-out app/numlib_open.c,$(foreach d,util io parser core fea field elements analyses elab study lib app,$(wildcard $(d)/*.c)))
CXXSRC = $(foreach d,analyses,$(wildcard $(d)/*.cpp))
LIBSRC = $(filter-out app/main.c,$(SRC))
OBJ = $(patsubst %.c,$(BUILD)/%.o,$(LIBSRC)) $(BUILD)/gen/grammar.o $(BUILD)/gen/lexer.o
BIN = $(BUILD)/msspice
PAGMO_SO = $(BUILD)/msspice-pagmo.so
NUM_SO = $(BUILD)/msspice-numeric.so
# The installed library: everything but the command (app/); the shared one
# exports msspice.h's functions alone (lib/msspice.map).
API_OBJ = $(filter-out $(BUILD)/app/%,$(OBJ))
SOVERSION = 0
SONAME  = libmsspice.so.$(SOVERSION)
API_SO  = $(BUILD)/api/$(SONAME)
API_A   = $(BUILD)/api/libmsspice.a

all: deps-check $(BIN)

# A plain make (and make install) only checks for the Debian packages that
# building needs (and Open MPI's with MPI=1); the README's commands install
# what is missing, through scripts/install-deps.sh: make demo what building
# and plotting need, make check (and .ci/run) everything the tests use too.
deps-check:
	@sh scripts/install-deps.sh --check build $(if $(filter 1,$(MPI)),mpi)
deps-install:
	@sh scripts/install-deps.sh --check-or-install
deps-run:
	@sh scripts/install-deps.sh --check-or-install build run

# one bison run makes both (a grouped target: make -j runs it once)
$(BUILD)/gen/grammar.c $(BUILD)/gen/grammar.h &: parser/grammar.y | deps-check
	@mkdir -p $(dir $@)
	bison -Wother -Wconflicts-sr -Wconflicts-rr -Werror -d -o $(BUILD)/gen/grammar.c $<

$(BUILD)/gen/lexer.c: parser/lexer.l $(BUILD)/gen/grammar.h | deps-check
	@mkdir -p $(dir $@)
	flex -o $@ $<

$(BUILD)/gen/%.o: $(BUILD)/gen/%.c
	$(CC) $(MS_CFLAGS) $(CFLAGS) $(SAN) -MMD -MP -Iparser -I$(BUILD)/gen -Wno-sign-compare -c -o $@ $<

# header dependencies from the compiler (-MMD -MP: a .d file beside each object);
# grammar.h only made first (order-only): the .d files name it where it is included
$(BUILD)/%.o: %.c | $(BUILD)/gen/grammar.h
	@mkdir -p $(dir $@)
	$(CC) $(MS_CFLAGS) $(CFLAGS) $(SAN) -MMD -MP -I$(BUILD)/gen -c -o $@ $<
$(BUILD)/%.o: %.cpp
	@mkdir -p $(dir $@)
	$(CXX) $(MS_CXXFLAGS) $(CFLAGS) $(SAN) -MMD -MP -c -o $@ $<
-include $(OBJ:.o=.d) $(BUILD)/app/main.d $(BUILD)/app/numlib_open.d $(patsubst %.cpp,$(BUILD)/%.d,$(CXXSRC))

$(BUILD)/libmsspice.a: $(OBJ)
	rm -f $@
	ar rcs $@ $^

# the command's own ms_numlib_fill (app/numlib_open.c) before the archive, whose util/numlib_fill.o it replaces
$(BIN): $(BUILD)/app/main.o $(BUILD)/app/numlib_open.o $(BUILD)/libmsspice.a | $(PAGMO_SO) $(NUM_SO)
	$(CC) $(MS_CFLAGS) $(CFLAGS) $(SAN) -o $@ $^ $(BIN_LIBS)

$(NUM_SO): $(BUILD)/util/numlib_fill.o
	$(CC) $(MS_CFLAGS) $(CFLAGS) $(SAN) -shared -Wl,--no-undefined -o $@ $^ $(NUM_LIBS)

$(PAGMO_SO): $(patsubst %.cpp,$(BUILD)/%.o,$(CXXSRC))
	$(CXX) $(MS_CXXFLAGS) $(CFLAGS) $(SAN) -shared -Wl,--no-undefined -o $@ $^ $(PAGMO_LIBS)

$(API_SO): $(API_OBJ) lib/msspice.map
	@mkdir -p $(dir $@)
	$(CC) $(MS_CFLAGS) $(CFLAGS) $(SAN) -shared -Wl,-soname,$(SONAME) -Wl,--version-script=lib/msspice.map \
	    -Wl,--no-undefined -o $@ $(API_OBJ) $(LDLIBS)

$(API_A): $(API_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@
	ar rcs $@ $^

api: $(API_SO) $(API_A) $(PAGMO_SO) $(NUM_SO)

# The main job: the thesis's microspeaker in its vented box (Table 8,
# original and optimised), simulated and plotted.
demo: deps-run
	@$(MAKE) --no-print-directory all
	$(BIN) run netlists/microspeaker-vented.cir -o $(BUILD)/microspeaker-vented.csv
	$(BIN) plot $(BUILD)/microspeaker-vented.csv -o $(BUILD)/microspeaker-vented.png \
	    --title "microspeaker, vented box: Table 8 original vs optimal"
	@echo "wrote $(BUILD)/microspeaker-vented.csv and $(BUILD)/microspeaker-vented.png"

# Every test: unit, golden (vs ngspice references), error corpus, and the
# same again under AddressSanitizer + UndefinedBehaviorSanitizer.
check: deps-install
	@$(MAKE) --no-print-directory all unit-tests api
	@$(MAKE) --no-print-directory MPI=1 BUILD=build-mpi build-mpi/msspice
	@sh tests/run.sh

bench: all
	@sh bench/run.sh

# libFuzzer (clang) on the netlist reader and elaboration, the CSV reader,
# the Gmsh reader and the driver-file readers, FUZZ_SECONDS each
# (tests/fuzz/run.sh).
FUZZ_SECONDS ?= 60
fuzz:
	@sh tests/fuzz/run.sh $(FUZZ_SECONDS)

install: all api
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/man/man1 $(DESTDIR)$(PREFIX)/share/man/man5 \
	    $(DESTDIR)$(PREFIX)/share/man/man3 $(DESTDIR)$(PREFIX)/include $(DESTDIR)$(PREFIX)/lib/pkgconfig \
	    $(DESTDIR)$(PREFIX)/lib/python3/dist-packages/msspice
	install -m 755 $(BIN) $(DESTDIR)$(PREFIX)/bin/msspice
	install -m 644 man/msspice.1 $(DESTDIR)$(PREFIX)/share/man/man1/
	install -m 644 man/msspice-netlist.5 $(DESTDIR)$(PREFIX)/share/man/man5/
	install -m 644 man/msspice.3 $(DESTDIR)$(PREFIX)/share/man/man3/
	install -m 644 lib/msspice.h $(DESTDIR)$(PREFIX)/include/
	install -m 755 $(API_SO) $(DESTDIR)$(PREFIX)/lib/$(SONAME)
	install -d $(DESTDIR)$(PREFIX)/lib/msspice
	install -m 755 $(PAGMO_SO) $(DESTDIR)$(PREFIX)/lib/msspice/msspice-pagmo.so
	install -m 755 $(NUM_SO) $(DESTDIR)$(PREFIX)/lib/msspice/msspice-numeric.so
	ln -sf $(SONAME) $(DESTDIR)$(PREFIX)/lib/libmsspice.so
	install -m 644 $(API_A) $(DESTDIR)$(PREFIX)/lib/libmsspice.a
	sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@VERSION@|$(VERSION)|' -e 's|@LIBS@|$(LDLIBS)|' lib/msspice.pc.in \
	    > $(DESTDIR)$(PREFIX)/lib/pkgconfig/msspice.pc
	install -m 644 python/msspice/__init__.py $(DESTDIR)$(PREFIX)/lib/python3/dist-packages/msspice/
	echo 'LIBRARY = "$(PREFIX)/lib/$(SONAME)"' > $(DESTDIR)$(PREFIX)/lib/python3/dist-packages/msspice/_installed.py

clean:
	rm -rf $(BUILD) build-san build-cov build-fuzz build-mpi

# the link line, for the builds outside this file (tests/fuzz/run.sh)
print-ldlibs:
	@echo $(LDLIBS)

.PHONY: all api deps-check deps-install deps-run demo check bench fuzz install clean print-ldlibs

UNIT_SRC = $(wildcard tests/unit/*.c)
UNIT_BIN = $(patsubst tests/unit/%.c,$(BUILD)/tests/unit/%,$(UNIT_SRC))

$(BUILD)/tests/unit/%: tests/unit/%.c $(BUILD)/libmsspice.a
	@mkdir -p $(dir $@)
	$(CC) $(MS_CFLAGS) $(CFLAGS) $(SAN) -MMD -MP -MF $@.d -I$(BUILD)/gen -I/usr/include/suitesparse -o $@ $< $(BUILD)/libmsspice.a $(LDLIBS)
-include $(UNIT_BIN:=.d)

unit-tests: $(UNIT_BIN)

.PHONY: unit-tests
