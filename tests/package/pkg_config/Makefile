# A consumer of an installed rotkit that knows rotkit only through pkg-config, built by the test
# package.pkg_config (tests/CMakeLists.txt) with PKG_CONFIG_PATH at the install's pkgconfig
# directory:
#   make -f tests/package/pkg_config/Makefile SRCDIR=tests/package CXX=g++ STD=-std=c++17 check
# `check` verifies that `pkg-config --cflags rotkit` is one -I flag and nothing else (no
# floating-point flag, no definition) and that --libs is empty (header-only), builds main.cpp
# with those flags and the version pkg-config reports (main.cpp checks <rotkit/version.hpp>
# against it), and runs it.
# covers: REQ-PKG-1, REQ-PKG-2

PKG_CONFIG ?= pkg-config
SRCDIR ?= .
STD ?= -std=c++17
ROTKIT_CFLAGS := $(shell $(PKG_CONFIG) --cflags rotkit)
ROTKIT_LIBS := $(shell $(PKG_CONFIG) --libs rotkit)
ROTKIT_VERSION := $(shell $(PKG_CONFIG) --modversion rotkit)

.PHONY: check flags
check: rotkit_consumer
	./rotkit_consumer

flags:
	@$(PKG_CONFIG) --exists --print-errors rotkit
	@case "$(strip $(ROTKIT_CFLAGS))" in -I*\ *|'') echo "rotkit.pc: Cflags must be one -I flag, not '$(ROTKIT_CFLAGS)'"; exit 1;; -I*) ;; *) echo "rotkit.pc: Cflags must be one -I flag, not '$(ROTKIT_CFLAGS)'"; exit 1;; esac
	@test -z "$(strip $(ROTKIT_LIBS))" || { echo "rotkit.pc: Libs must be empty, not '$(ROTKIT_LIBS)'"; exit 1; }
	@echo "pkg-config: rotkit $(ROTKIT_VERSION), Cflags $(ROTKIT_CFLAGS)"

rotkit_consumer: $(SRCDIR)/main.cpp flags
	$(CXX) $(STD) $(CXXFLAGS) $(ROTKIT_CFLAGS) '-DROTKIT_EXPECTED_VERSION="$(ROTKIT_VERSION)"' -o $@ $(SRCDIR)/main.cpp
