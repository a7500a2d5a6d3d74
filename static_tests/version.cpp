// <rotkit/version.hpp>: the three parts and their encoding in ROTKIT_VERSION, usable in #if. That
// they equal CMake's project(VERSION), the installed package version file and rotkit.pc is
// checked by the package.* consumer tests (tests/package/main.cpp).
// covers: REQ-PKG-1
#include <rotkit/version.hpp>

#if !defined(ROTKIT_VERSION_MAJOR) || !defined(ROTKIT_VERSION_MINOR) || !defined(ROTKIT_VERSION_PATCH)
#error "version.hpp must define ROTKIT_VERSION_MAJOR, _MINOR and _PATCH"
#endif
#if ROTKIT_VERSION != ROTKIT_VERSION_MAJOR * 10000 + ROTKIT_VERSION_MINOR * 100 + ROTKIT_VERSION_PATCH
#error "ROTKIT_VERSION must be MAJOR * 10000 + MINOR * 100 + PATCH"
#endif

static_assert(ROTKIT_VERSION_MAJOR >= 0 && ROTKIT_VERSION_MINOR >= 0 && ROTKIT_VERSION_PATCH >= 0);
static_assert(ROTKIT_VERSION_MINOR <= 99 && ROTKIT_VERSION_PATCH <= 99, "the encoding needs two decimal digits each");
static_assert(ROTKIT_VERSION / 10000 == ROTKIT_VERSION_MAJOR && ROTKIT_VERSION / 100 % 100 == ROTKIT_VERSION_MINOR &&
              ROTKIT_VERSION % 100 == ROTKIT_VERSION_PATCH);
// The umbrella header includes it.
#include <rotkit/rotkit.hpp>
static_assert(ROTKIT_VERSION >= 100, "rotkit 0.1.0 or later");
