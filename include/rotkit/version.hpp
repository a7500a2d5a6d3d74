// rotkit/version.hpp — the version of this copy of rotkit.
//
// These three macros are the one source of truth for the version: the top-level CMakeLists.txt
// reads them (file(STRINGS) and a regex) and passes them to project(VERSION), from which the
// installed rotkitConfigVersion.cmake and rotkit.pc take theirs, so nothing is kept in sync by
// hand. Each part is a plain decimal integer literal on its own `#define` line.
//
// ROTKIT_VERSION encodes the three parts in one integer for `#if` tests, as {fmt}'s FMT_VERSION
// does: MAJOR * 10000 + MINOR * 100 + PATCH (0.1.0 is 100, 1.2.3 is 10203), so versions compare
// in order as integers. Invariant: MINOR and PATCH are at most 99 (checked below).
//
// Example:
//   #include <rotkit/version.hpp>
//   #if ROTKIT_VERSION < 100  // before 0.1.0
//   #error "this code needs rotkit 0.1.0 or later"
//   #endif
#ifndef ROTKIT_VERSION_HPP
#define ROTKIT_VERSION_HPP

#include "config.hpp"

// NOLINTBEGIN(cppcoreguidelines-macro-usage): macros, not constexpr constants, because they are
// read by `#if`, by CMake and by pkg-config's build, before any C++ is parsed.
#define ROTKIT_VERSION_MAJOR 0
#define ROTKIT_VERSION_MINOR 1
#define ROTKIT_VERSION_PATCH 0

#define ROTKIT_VERSION (ROTKIT_VERSION_MAJOR * 10000 + ROTKIT_VERSION_MINOR * 100 + ROTKIT_VERSION_PATCH)
// NOLINTEND(cppcoreguidelines-macro-usage)

#if ROTKIT_VERSION_MINOR > 99 || ROTKIT_VERSION_PATCH > 99
#error "rotkit: ROTKIT_VERSION_MINOR and ROTKIT_VERSION_PATCH must be at most 99 (ROTKIT_VERSION encoding)"
#endif

#endif  // ROTKIT_VERSION_HPP
