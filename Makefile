# mechanim - build, test and demo targets. See README.md.
#   make            build ./mechanim and build/libmechanim.a
#   make test       unit, physics-oracle, render, golden, video and CLI tests
#   make demo       render every scene of scenes/ into out/
#   make deps       install the Debian packages (as root)
#   make bench      benchmarks
#   make WERROR=1   treat warnings as errors (CI)

CC      ?= cc
CFLAGS  ?= -O2 -g
WARN    := -std=c11 -Wall -Wextra -Wpedantic
# Floating point as the source says: no fused multiply-adds (GCC fuses by default, so
# -march=native would change results), never -ffast-math. Golden digests rely on it.
FPFLAGS := -ffp-contract=off
ifeq ($(WERROR),1)
WARN    += -Werror
endif

# The Debian packages the build and the tests need (make deps installs them).
DEB_PKGS := build-essential pkg-config libosmesa6-dev libegl-dev libgl-dev libegl-mesa0 \
            libgl1-mesa-dri libpng-dev zlib1g-dev libfreetype-dev fonts-dejavu-core fonts-dejavu-extra \
            fonts-lmodern libavcodec-dev \
            libavformat-dev libavutil-dev libswscale-dev ffmpeg python3

PKGS := egl libpng zlib freetype2 libavcodec libavformat libavutil libswscale
# OSMesa is optional: Mesa 25.1 removed it, and the EGL backend serves without it.
HAVE_OSMESA := $(shell pkg-config --exists osmesa 2>/dev/null && echo 1)
ifeq ($(HAVE_OSMESA),1)
PKGS    += osmesa
DEFS    += -DHAVE_OSMESA=1
endif

ROOT     := $(abspath .)
DEFS     += -D_POSIX_C_SOURCE=200809L -DMECHANIM_SHADER_DIR='"$(ROOT)/shaders"' \
            -DMECHANIM_ROOT='"$(ROOT)"'
CPPFLAGS += -Isrc $(DEFS) $(shell pkg-config --cflags $(PKGS) 2>/dev/null) -MMD -MP
LDLIBS   += $(shell pkg-config --libs $(PKGS) 2>/dev/null) -lpthread -lm

BUILD    := build
LIB_SRC  := $(sort $(wildcard src/core/*.c src/sim/*.c src/visual/*.c src/text/*.c \
                               src/render/*.c src/output/*.c src/scene/*.c \
                               src/pipeline/*.c))
CLI_SRC  := $(sort $(wildcard src/cli/*.c))
TEST_SRC := $(sort $(wildcard tests/unit/test_*.c))
BENCH_SRC:= $(sort $(wildcard tests/bench/bench_*.c))
LIB_OBJ  := $(LIB_SRC:%.c=$(BUILD)/%.o)
CLI_OBJ  := $(CLI_SRC:%.c=$(BUILD)/%.o)
TESTS    := $(TEST_SRC:tests/unit/%.c=$(BUILD)/tests/%)
FUZZ_NAMES := ini expr scene set golden
# each fuzz harness built with $(CC) and tests/fuzz/replay.c: runs its regression inputs and seeds
REPLAYS  := $(FUZZ_NAMES:%=$(BUILD)/tests/fuzz_%_replay)
BENCHES  := $(BENCH_SRC:tests/bench/%.c=$(BUILD)/bench/%)
LIB      := $(BUILD)/libmechanim.a

.PHONY: all test demo deps bench clean check-deps golden-update
all: check-deps mechanim

# Install the missing Debian packages when run as root; otherwise say what to install.
check-deps:
	@if command -v dpkg >/dev/null 2>&1; then \
	  have=" $$(dpkg-query -W -f='$${db:Status-Status} $${Package}\n' $(DEB_PKGS) 2>/dev/null | \
	           awk '$$1 == "installed" { printf "%s ", $$2 }')"; \
	  missing=$$(for p in $(DEB_PKGS); do case "$$have" in *" $$p "*) ;; *) echo $$p;; esac; done); \
	  if [ -n "$$missing" ] && [ "$$(id -u)" = 0 ]; then \
	    echo "mechanim: installing Debian packages:" $$missing; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null; \
	  elif [ -n "$$missing" ]; then \
	    echo "mechanim: missing Debian packages; install them (as root) with:"; \
	    echo "  apt-get install" $$missing; exit 2; fi; \
	elif ! pkg-config --exists $(PKGS); then \
	  echo "mechanim: missing libraries: $(PKGS) (pkg-config), ffmpeg, DejaVu fonts"; exit 2; fi

mechanim: $(CLI_OBJ) $(LIB)
	$(CC) $(CFLAGS) -o $@ $(CLI_OBJ) $(LIB) $(LDLIBS)

$(LIB): $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(WARN) $(FPFLAGS) $(CFLAGS) $(CPPFLAGS) -c $< -o $@

$(BUILD)/tests/%: tests/unit/%.c $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(WARN) $(FPFLAGS) $(CFLAGS) $(CPPFLAGS) -Itests/unit $< -o $@ $(LIB) $(LDLIBS)

$(BUILD)/tests/fuzz_%_replay: tests/fuzz/fuzz_%.c tests/fuzz/replay.c $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(WARN) $(FPFLAGS) $(CFLAGS) $(CPPFLAGS) -Itests/fuzz -DFUZZ_NAME='"$*"' $< tests/fuzz/replay.c \
	  -o $@ $(LIB) $(LDLIBS)

$(BUILD)/bench/%: tests/bench/%.c $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(WARN) $(FPFLAGS) $(CFLAGS) $(CPPFLAGS) -Itests/unit $< -o $@ $(LIB) $(LDLIBS)

test: all $(TESTS) $(REPLAYS)
	@sh tests/run.sh $(TESTS) $(REPLAYS)

demo: all
	@sh tests/demo.sh

bench: all $(BENCHES)
	@for b in $(BENCHES); do $$b || exit 1; done

deps:
	@if [ "$$(id -u)" != 0 ]; then \
	  echo "make deps: run as root, or install: apt-get install $(DEB_PKGS)"; exit 2; fi
	@$(MAKE) -s check-deps

clean:
	rm -rf $(BUILD) mechanim

-include $(LIB_OBJ:.o=.d) $(CLI_OBJ:.o=.d)

# Record the golden baselines for both renderers the tests use (a deliberate act: commit the
# result on its own, saying what changed in the pictures and why). The context backend does
# not change the pixels, so one backend serves.
golden-update: all
	@for d in llvmpipe softpipe; do GALLIUM_DRIVER=$$d ./mechanim check --update || exit 1; done

# Proof that golden checks hold across builds: rebuild at -O0 and at -O2 -march=native (own
# build directories) and check every scene on both drivers with each.
.PHONY: golden-builds
golden-builds: check-deps
	@for cfg in "O0:-O0 -g" "native:-O2 -g -march=native"; do \
	  dir=build-$${cfg%%:*}; \
	  $(MAKE) --no-print-directory -s BUILD=$$dir CFLAGS="$${cfg#*:}" $$dir/mechanim || exit 1; \
	  for d in llvmpipe softpipe; do \
	    GALLIUM_DRIVER=$$d ./$$dir/mechanim check > $$dir/check.txt; rc=$$?; \
	    printf '%s, %s: %s\n' "$$dir" "$$d" "$$(tail -1 $$dir/check.txt)"; \
	    [ $$rc -eq 0 ] || exit 1; done; done

# ---- make sanitize: the whole test suite under AddressSanitizer and UBSan -------------------
# A separate build (build-san/, its CLI build-san/mechanim) so it never mixes with the normal one.
# LSan suppressions (tests/lsan.supp) name only third-party libraries (Mesa, LLVM, ffmpeg).
SAN_BUILD  := build-san
SAN_CFLAGS := -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer
# EGL's eglTerminate dlcloses Mesa's driver, which makes the blocks its globals still point to
# look leaked and unnamed: preloading the driver keeps it mapped (ASan then needs
# verify_asan_link_order=0, as its runtime is no longer first in the library list).
SAN_DRI    := $(firstword $(wildcard /usr/lib/*/dri/swrast_dri.so /usr/lib/dri/swrast_dri.so))
SAN_ENV    := ASAN_OPTIONS=detect_leaks=1:verify_asan_link_order=0 \
              LSAN_OPTIONS=suppressions=$(ROOT)/tests/lsan.supp:print_suppressions=0 \
              UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
              $(if $(SAN_DRI),LD_PRELOAD=$(SAN_DRI))
.PHONY: sanitize san-build
sanitize: check-deps
	@$(MAKE) --no-print-directory BUILD=$(SAN_BUILD) CFLAGS="$(SAN_CFLAGS)" san-build
	@$(SAN_ENV) MECHANIM=./$(SAN_BUILD)/mechanim MECHANIM_LOG=$(SAN_BUILD)/test-log.txt \
	  sh tests/run.sh $(TESTS:$(BUILD)/%=$(SAN_BUILD)/%) $(REPLAYS:$(BUILD)/%=$(SAN_BUILD)/%)

san-build: $(BUILD)/mechanim $(TESTS) $(REPLAYS)

$(BUILD)/mechanim: $(CLI_OBJ) $(LIB)
	$(CC) $(CFLAGS) -o $@ $(CLI_OBJ) $(LIB) $(LDLIBS)

# ---- make fuzz: libFuzzer harnesses of tests/fuzz/ (no GL context needed) -------------------
# Each harness runs FUZZ_TIME seconds (default 60), or FUZZ_RUNS executions when that is set
# (the campaign's figures: make fuzz FUZZ_RUNS=2100000), from a corpus seeded with scenes/*.scene,
# tests/fuzz/expr.seeds and the scenes' own values; crashes land in build/fuzz/crash-NAME-*.
# The library is compiled again with clang, ASan, UBSan and coverage into build/fuzz/obj/.
FUZZ_TIME     ?= 60
FUZZ_BUILD    := build/fuzz
FUZZ_CC       := clang
FUZZ_DEB_PKGS := clang libclang-rt-14-dev libclang-common-14-dev
FUZZ_SAN      := -fsanitize=address,undefined -fno-sanitize-recover=undefined -O1 -g \
                 -fno-omit-frame-pointer -DSYM_MAX_WORK=200000L
FUZZ_MAXLEN_ini := 65536
FUZZ_MAXLEN_expr := 300000
FUZZ_MAXLEN_scene := 65536
FUZZ_MAXLEN_set := 4096
FUZZ_MAXLEN_golden := 65536
FUZZ_LIB_OBJ  := $(LIB_SRC:%.c=$(FUZZ_BUILD)/obj/%.o)
FUZZERS       := $(FUZZ_NAMES:%=$(FUZZ_BUILD)/fuzz_%)
-include $(FUZZ_LIB_OBJ:.o=.d) $(FUZZERS:=.d) # header changes rebuild the fuzz objects too
# short allocation stacks and a small quarantine: scene loads allocate a lot, and this doubles
# the executions per second; a crash found is rerun on its input for the full report
FUZZ_ENV      := ASAN_OPTIONS=malloc_context_size=2:quarantine_size_mb=16
.PHONY: fuzz fuzz-build fuzz-deps fuzz-corpus
.SECONDARY: $(FUZZ_LIB_OBJ) # reached only through the fuzz_% pattern: keep them between runs

fuzz-deps:
	@$(MAKE) --no-print-directory -s check-deps DEB_PKGS="$(DEB_PKGS) $(FUZZ_DEB_PKGS)"

$(FUZZ_BUILD)/obj/%.o: %.c
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(WARN) $(FUZZ_SAN) -fsanitize=fuzzer-no-link $(CPPFLAGS) -c $< -o $@

$(FUZZ_BUILD)/fuzz_%: tests/fuzz/fuzz_%.c $(FUZZ_LIB_OBJ)
	$(FUZZ_CC) $(WARN) $(FUZZ_SAN) -fsanitize=fuzzer $(CPPFLAGS) -Itests/fuzz $< \
	  $(FUZZ_LIB_OBJ) -o $@ $(LDLIBS)

fuzz-build: fuzz-deps $(FUZZERS)

# Seed corpora: scene files for the INI and scene harnesses, one expression per file for the
# expression harness, one "section.key=value" per file (after a scene-choosing byte) for --set.
fuzz-corpus:
	@for n in $(FUZZ_NAMES); do mkdir -p $(FUZZ_BUILD)/corpus-$$n; done
	@cp scenes/*.scene $(FUZZ_BUILD)/corpus-ini/
	@cp scenes/*.scene $(FUZZ_BUILD)/corpus-scene/
	@cp tests/golden/*.txt $(FUZZ_BUILD)/corpus-golden/
	@i=0; { cat tests/fuzz/expr.seeds; sed -n 's/^[A-Za-z_][A-Za-z0-9_.]* *= *//p' scenes/*.scene; } | \
	  sort -u | while IFS= read -r line; do i=$$((i + 1)); \
	  printf '%s' "$$line" > $(FUZZ_BUILD)/corpus-expr/seed$$i; done
	@i=0; while IFS= read -r line; do i=$$((i + 1)); \
	  printf '\000%s\n' "$$line" > $(FUZZ_BUILD)/corpus-set/base$$i-0; \
	  printf '\001%s\n' "$$line" > $(FUZZ_BUILD)/corpus-set/base$$i-1; done < tests/fuzz/set.seeds
	@for f in scenes/*.scene; do awk '/^\[/ { s = substr($$0, 2, length($$0) - 2); next } \
	  /^[A-Za-z_].*=/ && s != "" { k = $$0; sub(/ *=.*/, "", k); v = $$0; sub(/^[^=]*= */, "", v); \
	  print s "." k "=" v }' $$f; done | sort -u | head -400 | while IFS= read -r line; do \
	  i=$$((i + 1)); printf '\001%s\n' "$$line" > $(FUZZ_BUILD)/corpus-set/seed$$i; done

fuzz: fuzz-build fuzz-corpus
	@$(foreach n,$(FUZZ_NAMES),echo "fuzz_$(n): $(FUZZ_TIME) s, log $(FUZZ_BUILD)/fuzz_$(n).log" && \
	  { $(FUZZ_ENV) $(FUZZ_BUILD)/fuzz_$(n) $(if $(FUZZ_RUNS),-runs=$(FUZZ_RUNS),-max_total_time=$(FUZZ_TIME)) -max_len=$(FUZZ_MAXLEN_$(n)) \
	    -timeout=60 -rss_limit_mb=4096 -print_final_stats=1 \
	    -artifact_prefix=$(FUZZ_BUILD)/crash-$(n)- $(FUZZ_BUILD)/corpus-$(n) \
	    > $(FUZZ_BUILD)/fuzz_$(n).log 2>&1 || { tail -40 $(FUZZ_BUILD)/fuzz_$(n).log; exit 1; }; } && \
	  grep -E '^stat::number_of_executed_units' $(FUZZ_BUILD)/fuzz_$(n).log;)
