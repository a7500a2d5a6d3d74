// Consumer of an installed or add_subdirectory'd rotkit: it needs nothing but rotkit::rotkit and
// the umbrella header, and uses only what README and the API contract promise.
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;

constexpr auto R = rotkit::rot_z(30_deg) * rotkit::rot_x(45_deg);
static_assert(rotkit::is_rotation(R.matrix()));
static_assert(rotkit::rot_z(90_deg).matrix() == rotkit::mat3<double>{0, -1, 0, 1, 0, 0, 0, 0, 1});
static_assert(rotkit::sin(30_deg) == 0.5 && rotkit::cos(60_deg) == 0.5);
static_assert(R.inverse().matrix() == rotkit::transpose(R.matrix()));
static_assert(rotkit::rotation2(90_degf) * rotkit::vec2<float>{1, 0} == rotkit::vec2<float>{0, 1});

int main() {
  // The same rotation at run time equals the compile-time one, bit for bit.
  volatile double deg = 30.0;
  const auto r = rotkit::rot_z(rotkit::degrees<double>{deg}) * rotkit::rot_x(45_deg);
  return r.matrix() == R.matrix() ? 0 : 1;
}
