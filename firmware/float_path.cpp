// firmware/float_path.cpp — rotkit's float path as firmware uses it, one extern "C" function per
// operation. Compiled by the cross compiler with -Wdouble-promotion -Werror and checked as an
// object (firmware/CMakeLists.txt, test fw.objects.float_path): it must reference no soft-double
// helper (__aeabi_d*, __aeabi_*2d, ...) and no libm function (sinf, cosf, sqrtf, ...), i.e.
// float code stays float and rotkit brings its own maths. The suite (firmware/suite.cpp) also
// calls these functions and compares their results bit for bit, so the checked code is the code
// that runs. The code sizes in docs/embedded.md are measured on firmware/code_size.cpp, which
// holds the same operations one per object.
// covers: REQ-FW-6
#include <cstddef>
#include <cstdint>

#include <rotkit/fixed.hpp>
#include <rotkit/lut.hpp>
#include <rotkit/rotkit.hpp>

namespace rotkit_fw {
// Tables in flash: constant-initialised (fw.objects.* check .rodata and the absence of any
// .init_array entry).
inline constexpr auto float_path_sin_f512 = rotkit::lut::sin_table<float, 512>();
inline constexpr auto float_path_sincos_q15 = rotkit::lut::sincos_table<rotkit::q15, 256>();
}  // namespace rotkit_fw

extern "C" {

float rotkit_fw_sin_f(float x) { return rotkit::math::sin(x); }
float rotkit_fw_cos_f(float x) { return rotkit::math::cos(x); }
void rotkit_fw_sincos_f(float x, float* s, float* c) {
  const auto r = rotkit::math::sincos(x);
  *s = r.sin;
  *c = r.cos;
}
float rotkit_fw_sin_deg_f(float x) { return rotkit::sin(rotkit::degrees<float>{x}); }
void rotkit_fw_sincos_turn_f(float x, float* s, float* c) {
  const auto r = rotkit::sincos(rotkit::turns<float>{x});
  *s = r.sin;
  *c = r.cos;
}
float rotkit_fw_sqrt_f(float x) { return rotkit::math::sqrt(x); }
float rotkit_fw_atan2_f(float y, float x) { return rotkit::atan2(y, x).value(); }

// p' = R(a) p, R built from an angle in radians (sincos included).
void rotkit_fw_rot2_apply_f(float a, const float* p, float* out) {
  const rotkit::vec2<float> r = rotkit::rotation2<float>(rotkit::radians<float>{a}) * rotkit::vec2<float>{p[0], p[1]};
  out[0] = r[0];
  out[1] = r[1];
}
// p' = R p for a stored rotation3 (the apply alone: 9 multiplications, 6 additions).
void rotkit_fw_rot3_apply_f(const rotkit::rotation3<float>* r, const float* p, float* out) {
  const rotkit::vec3<float> v = *r * rotkit::vec3<float>{p[0], p[1], p[2]};
  out[0] = v[0];
  out[1] = v[1];
  out[2] = v[2];
}
// rot_z(a) * rot_x(b) composed at run time, applied.
void rotkit_fw_rot3_compose_apply_f(float a_deg, float b_deg, const float* p, float* out) {
  const rotkit::rotation3<float> r =
      rotkit::rot_z(rotkit::degrees<float>{a_deg}) * rotkit::rot_x(rotkit::degrees<float>{b_deg});
  const rotkit::vec3<float> v = r * rotkit::vec3<float>{p[0], p[1], p[2]};
  out[0] = v[0];
  out[1] = v[1];
  out[2] = v[2];
}

float rotkit_fw_lut_nearest_f(float phase) {
  return rotkit::lut::lookup_nearest(rotkit_fw::float_path_sin_f512, rotkit::turns<float>{phase});
}
float rotkit_fw_lut_linear_f(float phase) {
  return rotkit::lut::lookup_linear(rotkit_fw::float_path_sin_f512, rotkit::turns<float>{phase});
}
float rotkit_fw_lut_cubic_f(float phase) {
  return rotkit::lut::lookup_cubic(rotkit_fw::float_path_sin_f512, rotkit::turns<float>{phase});
}
std::int32_t rotkit_fw_lut_q15_sin(std::uint32_t index) {
  return rotkit_fw::float_path_sincos_q15[index % rotkit_fw::float_path_sincos_q15.size()].sin.raw();
}

}  // extern "C"
