// Consumer of rotkit through each way in (find_package of an install, add_subdirectory, FetchContent,
// pkg-config with a Makefile): it needs nothing but rotkit's include directory and the umbrella
// header, and uses only what README and the API contract promise.
#include <rotkit/rotkit.hpp>

using namespace rotkit::literals;

// The version: ROTKIT_EXPECTED_VERSION ("MAJOR.MINOR.PATCH") is given by the build that consumes
// rotkit, from its package metadata (CMake's project(VERSION) and version file, or pkg-config's
// --modversion); <rotkit/version.hpp>, included by the umbrella header, must say the same.
#ifndef ROTKIT_EXPECTED_VERSION
#error "compile with -DROTKIT_EXPECTED_VERSION='\"MAJOR.MINOR.PATCH\"'"
#endif
#define ROTKIT_CONSUMER_STR(x) #x
#define ROTKIT_CONSUMER_XSTR(x) ROTKIT_CONSUMER_STR(x)
constexpr bool same_text(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}
static_assert(same_text(ROTKIT_CONSUMER_XSTR(ROTKIT_VERSION_MAJOR) "." ROTKIT_CONSUMER_XSTR(
                            ROTKIT_VERSION_MINOR) "." ROTKIT_CONSUMER_XSTR(ROTKIT_VERSION_PATCH),
                        ROTKIT_EXPECTED_VERSION),
              "<rotkit/version.hpp> and the package metadata disagree on rotkit's version");
static_assert(ROTKIT_VERSION == ROTKIT_VERSION_MAJOR * 10000 + ROTKIT_VERSION_MINOR * 100 + ROTKIT_VERSION_PATCH);

constexpr auto R = rotkit::rot_z(30_deg) * rotkit::rot_x(45_deg);
static_assert(rotkit::is_rotation(R.matrix()));
static_assert(rotkit::rot_z(90_deg).matrix() == rotkit::mat3<double>{0, -1, 0, 1, 0, 0, 0, 0, 1});
static_assert(rotkit::sin(30_deg) == 0.5 && rotkit::cos(60_deg) == 0.5);
static_assert(R.inverse().matrix() == rotkit::transpose(R.matrix()));
static_assert(rotkit::rotation2(90_degf) * rotkit::vec2<float>{1, 0} == rotkit::vec2<float>{0, 1});

// A quarter turn about z from a quaternion, an axis-angle and Euler angles, at run time with the
// consumer's own flags (rotkit's target adds none): exactly the matrix (0 -1 0; 1 0 0; 0 0 1).
template <class T>
bool exact_quarter_turns(T h, T ninety) {
  const rotkit::mat3<T> rz{0, -1, 0, 1, 0, 0, 0, 0, 1};
  const auto q = rotkit::quaternion<T>::from_unnormalized(h, 0, 0, h);
  const rotkit::axis_angle<T, rotkit::degree> aa{rotkit::vec3<T>{0, 0, 1}, rotkit::degrees<T>{ninety}};
  const rotkit::yaw_pitch_roll<T, rotkit::degree> e{rotkit::degrees<T>{ninety}, rotkit::degrees<T>{0},
                                                    rotkit::degrees<T>{0}};
  return rotkit::rotation_cast<rotkit::rotation3<T>>(q).matrix() == rz &&
         rotkit::rotation_cast<rotkit::rotation3<T>>(aa).matrix() == rz &&
         rotkit::rotation_cast<rotkit::rotation3<T>>(e).matrix() == rz;
}

int main() {
  // The same rotation at run time equals the compile-time one, bit for bit.
  volatile double deg = 30.0;
  const auto r = rotkit::rot_z(rotkit::degrees<double>{deg}) * rotkit::rot_x(45_deg);
  volatile float hf = 0.70710678f, nf = 90.0f;
  volatile double hd = 0.70710678118654752, nd = 90.0;
  const bool quarters = exact_quarter_turns<float>(hf, nf) && exact_quarter_turns<double>(hd, nd);
  return r.matrix() == R.matrix() && quarters ? 0 : 1;
}
