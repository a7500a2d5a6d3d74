// tests/objects/table_probe.cpp — rotkit tables declared the way docs/embedded.md tells firmware
// to declare them. The host object checks (tests/objects/CMakeLists.txt) require that the
// compiler (GCC and Clang) puts them in .rodata and emits no dynamic initialiser for them.
#include <cstddef>
#include <cstdint>

#include <rotkit/fixed.hpp>
#include <rotkit/lut.hpp>
#include <rotkit/rotation2.hpp>

namespace rotkit_objects {
inline constexpr auto probe_sin_q15 = rotkit::lut::sin_table<rotkit::q15, 1024>();
inline constexpr auto probe_sincos_q31 = rotkit::lut::sincos_table<rotkit::q31, 256>();
inline constexpr auto probe_cos_f = rotkit::lut::cos_table<float, 256>(rotkit::lut::quarter_wave);
inline constexpr auto probe_rot2_d = rotkit::lut::rotation_table<rotkit::rotation2<double>, 64>();
static constexpr auto probe_rot_q15 = rotkit::lut::rotation_table<rotkit::fixed_rotation2<rotkit::q15>, 128>();
}  // namespace rotkit_objects

// Odr-uses of every table (an inline variable nobody uses need not be emitted at all).
extern "C" std::int32_t rotkit_objects_probe(std::size_t i) {
  using namespace rotkit_objects;
  const float f = probe_cos_f[i % probe_cos_f.size()];
  const double d = probe_rot2_d[i % probe_rot2_d.size()].sin();
  return probe_sin_q15[i % probe_sin_q15.size()].raw() + probe_sincos_q31[i % probe_sincos_q31.size()].cos.raw() +
         probe_rot_q15[i % probe_rot_q15.size()].sin().raw() + static_cast<std::int32_t>(f > 0.5f) +
         static_cast<std::int32_t>(d > 0.5);
}
