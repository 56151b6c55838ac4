# Builds examples/c/analyse_point against the stab-core-ffi static library.
#   make -C examples/c            # builds the library (cargo) and the program
#   make -C examples/c run
# CARGO_TARGET_DIR overrides where cargo puts the library (default: target/).
ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../..)
TARGET_DIR ?= $(if $(CARGO_TARGET_DIR),$(CARGO_TARGET_DIR),$(ROOT)/target)
LIB := $(TARGET_DIR)/release/libstab_core_ffi.a
CC ?= cc
CFLAGS ?= -std=c11 -O2 -Wall -Wextra -Werror -pedantic
# From `cargo rustc -p stab-core-ffi --release --crate-type staticlib -- --print native-static-libs`.
LDLIBS := -lgcc_s -lutil -lrt -lpthread -lm -ldl -lc
OUT ?= $(TARGET_DIR)/analyse_point

.PHONY: all run lib
all: $(OUT)

lib:
	cd $(ROOT) && cargo build -p stab-core-ffi --release

$(LIB): lib

$(OUT): analyse_point.c $(ROOT)/include/stab_core.h $(LIB)
	$(CC) $(CFLAGS) -D_DEFAULT_SOURCE -I$(ROOT)/include $< $(LIB) $(LDLIBS) -o $@

run: $(OUT)
	$(OUT)
