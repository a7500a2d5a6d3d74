// rotkit is C++17: an older standard is refused by config.hpp, which every public header includes
// first, with one #error that says so, and the compilation stops right after it (a fatal error),
// instead of thousands of lines about C++17 syntax further down. The twin is the same file at the
// build's own standard (C++17 or later).
// covers: REQ-PKG-3
// flags-fail: -std=c++14
// expect-gcc: error: #error "rotkit needs C\+\+17 or later
// expect-gcc: compilation terminated
// expect-clang: error: "rotkit needs C\+\+17 or later
// expect-clang: 2 errors generated
#include <rotkit/rotkit.hpp>

int main() { return 0; }
