// No implicit conversion from a number to an angle (the constructor is explicit).
// covers: REQ-API-1
// expect-gcc: conversion from .double. to non-scalar type .rotkit::radians<double>.
// expect-clang: no viable conversion from 'double' to 'const rotkit::radians<double>'
#include <rotkit/rotkit.hpp>

#ifdef ROTKIT_TWIN
constexpr rotkit::radians<double> a{1.0};
#else
constexpr rotkit::radians<double> a = 1.0;
#endif
int main() { return a.value() > 0 ? 0 : 1; }
