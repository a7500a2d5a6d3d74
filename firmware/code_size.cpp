// firmware/code_size.cpp — one rotkit operation per object, for the code sizes in
// docs/embedded.md (firmware/code_size.cmake compiles this file once per case with
// -DROTKIT_FW_SIZE_CASE=<n> and adds up the object's code and constant data). Each case is one
// extern "C" function taking its inputs as arguments, so nothing is folded away.
#include <cstdint>

#include <rotkit/lut.hpp>
#include <rotkit/rotkit.hpp>

#ifndef ROTKIT_FW_SIZE_CASE
#error "define ROTKIT_FW_SIZE_CASE (see firmware/code_size.cmake)"
#endif

extern "C" {
#if ROTKIT_FW_SIZE_CASE == 1  // math::sin(float)
float rotkit_size_case(float x) { return rotkit::math::sin(x); }
#elif ROTKIT_FW_SIZE_CASE == 2  // math::cos(float)
float rotkit_size_case(float x) { return rotkit::math::cos(x); }
#elif ROTKIT_FW_SIZE_CASE == 3  // math::sincos(float)
void rotkit_size_case(float x, float* s, float* c) {
  const auto r = rotkit::math::sincos(x);
  *s = r.sin;
  *c = r.cos;
}
#elif ROTKIT_FW_SIZE_CASE == 4  // rotkit::sincos(degrees<float>)
void rotkit_size_case(float x, float* s, float* c) {
  const auto r = rotkit::sincos(rotkit::degrees<float>{x});
  *s = r.sin;
  *c = r.cos;
}
#elif ROTKIT_FW_SIZE_CASE == 5  // rotation2<float> * vec2 (stored rotation: the apply alone)
void rotkit_size_case(const rotkit::rotation2<float>* r, const float* p, float* out) {
  const auto v = *r * rotkit::vec2<float>{p[0], p[1]};
  out[0] = v[0];
  out[1] = v[1];
}
#elif ROTKIT_FW_SIZE_CASE == 6  // rotation3<float> * vec3 (stored rotation: the apply alone)
void rotkit_size_case(const rotkit::rotation3<float>* r, const float* p, float* out) {
  const auto v = *r * rotkit::vec3<float>{p[0], p[1], p[2]};
  out[0] = v[0];
  out[1] = v[1];
  out[2] = v[2];
}
#elif ROTKIT_FW_SIZE_CASE == 7  // rotation2<float>(radians) built and applied (sincos included)
void rotkit_size_case(float a, const float* p, float* out) {
  const auto v = rotkit::rotation2<float>(rotkit::radians<float>{a}) * rotkit::vec2<float>{p[0], p[1]};
  out[0] = v[0];
  out[1] = v[1];
}
#elif ROTKIT_FW_SIZE_CASE == 8  // lookup_linear on a 256-entry float table (table: 1 KiB of .rodata)
inline constexpr auto table = rotkit::lut::sin_table<float, 256>();
float rotkit_size_case(float phase) { return rotkit::lut::lookup_linear(table, rotkit::turns<float>{phase}); }
#else
#error "unknown ROTKIT_FW_SIZE_CASE"
#endif
}
