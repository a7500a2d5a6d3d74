// rotkit frames example: an accelerometer reading taken in the sensor frame, expressed in the
// vehicle's body frame and then in the world frame, with frame-typed rotations
// (rotkit/frames.hpp). The worked example of docs/frames.md; every number printed is also
// proven by a static_assert or checked against the compile-time value, and the program returns
// 0 only if all run-time results equal them.
//
//   rotkit_frames
// covers: REQ-FW-8, REQ-FRM-1
#include <rotkit/frames.hpp>
#include <rotkit/rotkit.hpp>

#include <cstdio>
#include <type_traits>

namespace {
using namespace rotkit::literals;
using rotkit::vec3;

// The frames: empty types, nothing to register.
struct world {};   // x east, y north, z up
struct body {};    // the vehicle: x forward, y left, z up
struct sensor {};  // the IMU as mounted: on its side, its y axis along the body's z axis

// R_BS: sensor coordinates -> body coordinates. The IMU is mounted turned a quarter turn about the
// body's x axis: column j of R_BS is the sensor's axis j in body coordinates, so sensor y = body z.
constexpr auto R_BS = rotkit::frames<body, sensor>(rotkit::rot_x(90_deg));
// R_WB: body coordinates -> world coordinates. The vehicle heads north: body x = world y.
constexpr auto R_WB = rotkit::frames<world, body>(rotkit::rot_z(90_deg));
// R_WS = R_WB * R_BS: adjacent frames cancel (the body in the middle).
constexpr auto R_WS = R_WB * R_BS;
static_assert(std::is_same_v<decltype(R_WS), const rotkit::framed<world, sensor, rotkit::rotation3<double>>>);

// A reading at rest plus 0.5 m/s^2 of forward acceleration: the accelerometer measures the
// reaction to gravity along "up" (the sensor's y axis) and the acceleration along its x axis.
constexpr auto a_S = rotkit::in<sensor>(vec3<double>{0.5, 9.8125, 0});
constexpr auto a_B = R_BS * a_S;                                        // vec_in<body, ...>
constexpr auto a_W = R_WB * a_B;                                        // vec_in<world, ...>
static_assert(a_B == rotkit::in<body>(vec3<double>{0.5, 0, 9.8125}));   // forward, up
static_assert(a_W == rotkit::in<world>(vec3<double>{0, 0.5, 9.8125}));  // north, up
static_assert(R_WS * a_S == a_W);
// R_WB * a_S, a_W + a_B or R_BS * R_WB do not compile: the messages name the frames.

// The derivation's rows: row i of R_WS is world axis i expressed in sensor coordinates (world is
// the "rotated frame" of p' = (p . x', p . y', p . z')). World up, seen by the sensor, is its y axis:
constexpr auto up_S = R_WS.row(2);  // vec_in<sensor, ...>
static_assert(up_S == R_WS.inverse() * rotkit::in<world>(vec3<double>{0, 0, 1}));
static_assert(up_S == rotkit::in<sensor>(vec3<double>{0, 1, 0}));
// Columns: column j of R_WS is sensor axis j expressed in world coordinates.
static_assert(R_WS.col(0) == rotkit::in<world>(vec3<double>{0, 1, 0}));  // sensor x points north

// The same chain with a heading that is not a quarter turn (30 degrees east of north).
constexpr auto R_WB30 = rotkit::frames<world, body>(rotkit::rot_z(60_deg));
constexpr auto a_W30 = R_WB30 * R_BS * a_S;

// Zero overhead: the frames live only in the types.
static_assert(sizeof(R_WS) == sizeof(rotkit::rotation3<double>) && sizeof(a_W) == sizeof(vec3<double>));

template <class F>
void print(const char* name, const char* frame, const rotkit::vec_in<F, vec3<double>>& v) {
  // (+ 0.0 prints a -0, e.g. from negating a zero sine, as 0)
  std::printf("  %-28s = (%9.6f, %9.6f, %9.6f)  [%s]\n", name, v[0] + 0.0, v[1] + 0.0, v[2] + 0.0, frame);
}

void print_matrix(const char* title, const rotkit::mat3<double>& m) {
  std::printf("%s\n", title);
  for (std::size_t r = 0; r < 3; ++r)
    std::printf("    [%5.1f %5.1f %5.1f ]\n", m(r, 0) + 0.0, m(r, 1) + 0.0, m(r, 2) + 0.0);
}

// Run-time values the compiler cannot fold.
double opaque(double v) {
  volatile double x = v;
  return x;
}

}  // namespace

int main() {
  std::printf("rotkit frames: an accelerometer reading from sensor to body to world\n\n");
  print_matrix("R_BS = frames<body, sensor>(rot_x(90 deg))  (sensor -> body)", R_BS.matrix());
  print_matrix("R_WB = frames<world, body>(rot_z(90 deg))   (body -> world)", R_WB.matrix());
  print_matrix("R_WS = R_WB * R_BS                          (sensor -> world)", R_WS.matrix());
  std::printf("\n");

  // The same computation at run time, on values the compiler cannot see.
  const auto rt_BS = rotkit::frames<body, sensor>(rotkit::rot_x(rotkit::degrees<double>{opaque(90)}));
  const auto rt_WB = rotkit::frames<world, body>(rotkit::rot_z(rotkit::degrees<double>{opaque(90)}));
  const auto rt_a_S = rotkit::in<sensor>(vec3<double>{opaque(0.5), opaque(9.8125), 0});
  const auto rt_a_B = rt_BS * rt_a_S;
  const auto rt_a_W = rt_WB * rt_a_B;
  print("a_S (measured)", "sensor", rt_a_S);
  print("a_B = R_BS * a_S", "body", rt_a_B);
  print("a_W = R_WB * a_B", "world", rt_a_W);
  print("up_S = R_WS.row(2)", "sensor", (rt_WB * rt_BS).row(2));
  print("sensor x in world: col(0)", "world", (rt_WB * rt_BS).col(0));
  const auto rt_WB30 = rotkit::frames<world, body>(rotkit::rot_z(rotkit::degrees<double>{opaque(60)}));
  const auto rt_a_W30 = rt_WB30 * rt_BS * rt_a_S;
  print("a_W, heading 30 deg E of N", "world", rt_a_W30);

  const bool ok = rt_a_B == a_B && rt_a_W == a_W && (rt_WB * rt_BS).row(2) == up_S && rt_a_W30 == a_W30;
  std::printf("\nrun-time results %s the compile-time ones\n", ok ? "equal" : "DIFFER FROM");
  return ok ? 0 : 1;
}
