// rotkit demo: prints the derivation's rotation matrices (2D, and about z, x, y) for an angle
// given on the command line (default 30 deg), computed at run time, and checks them bit for bit
// against matrices the compiler computed (a constexpr table of every whole degree).
//
//   rotkit_demo            # 30 degrees
//   rotkit_demo 45         # degrees
//   rotkit_demo 1.2rad     # also: deg, turn, grad
// covers: REQ-FW-1, REQ-FW-8, REQ-DET-3
#include <rotkit/rotkit.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {
using namespace rotkit::literals;

// Compile time: sin and cos of every whole degree, proven at two points below.
constexpr std::array<rotkit::sincos_result<double>, 360> whole_degrees = [] {
  std::array<rotkit::sincos_result<double>, 360> t{};
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = rotkit::sincos(rotkit::degrees<double>{static_cast<double>(i)});
  return t;
}();
static_assert(whole_degrees[90].sin == 1 && whole_degrees[90].cos == 0);
static_assert(whole_degrees[30].sin == 0.5);

template <std::size_t N>
void print_matrix(const char* title, const rotkit::mat<double, N, N>& m) {
  std::printf("%s\n", title);
  for (std::size_t r = 0; r < N; ++r) {
    std::printf("  [");
    for (std::size_t c = 0; c < N; ++c) std::printf(" %19.16f", m(r, c));
    std::printf(" ]\n");
  }
}

void print_vec(const char* name, const rotkit::vec3<double>& v) {
  std::printf("    %s = (%.16f, %.16f, %.16f)\n", name, v[0], v[1], v[2]);
}

struct parsed_angle {
  bool ok;
  rotkit::degrees<double> deg;  // the angle in degrees when given in degrees
  rotkit::radians<double> rad;  // always
  bool in_degrees;
};

// "30", "30deg", "1.2rad", "0.25turn", "100grad".
parsed_angle parse(const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || !(v - v == 0)) return {false, {}, {}, false};
  if (*end == '\0' || std::strcmp(end, "deg") == 0) {
    const rotkit::degrees<double> d{v};
    return {true, d, d, true};
  }
  if (std::strcmp(end, "rad") == 0) return {true, {}, rotkit::radians<double>{v}, false};
  if (std::strcmp(end, "turn") == 0) return {true, {}, rotkit::turns<double>{v}, false};
  if (std::strcmp(end, "grad") == 0) return {true, {}, rotkit::gradians<double>{v}, false};
  return {false, {}, {}, false};
}

template <class A>
int show(A a, bool whole_degree, std::size_t table_index) {
  const rotkit::rotation2 r2(a);
  const auto rz = rotkit::rot_z(a);
  const auto rx = rotkit::rot_x(a);
  const auto ry = rotkit::rot_y(a);
  print_matrix("2D rotation, counter-clockwise:  p' = [cos -sin; sin cos] p", r2.matrix());
  print_matrix("about z (x toward y):", rz.matrix());
  print_matrix("about x (y toward z):", rx.matrix());
  print_matrix("about y (z toward x):", ry.matrix());
  const rotkit::rotation3<double> R = rz * rx * ry;
  print_matrix("composition Rz * Rx * Ry:", R.matrix());
  std::printf("  rows of the composition = axes of the rotated frame:\n");
  print_vec("x'", R.row(0));
  print_vec("y'", R.row(1));
  print_vec("z'", R.row(2));

  bool ok = rotkit::is_rotation(r2.matrix()) && rotkit::is_rotation(R.matrix()) &&
            R.inverse().matrix() == rotkit::transpose(R.matrix());
  std::printf("\nchecks:\n  is_rotation (2D, composition), inverse == transpose: %s\n", ok ? "yes" : "NO");
  if (whole_degree) {
    const auto& ct = whole_degrees[table_index];
    const bool same = r2.matrix() == rotkit::mat2<double>{ct.cos, -ct.sin, ct.sin, ct.cos} &&
                      rz.matrix() == rotkit::mat3<double>{ct.cos, -ct.sin, 0, ct.sin, ct.cos, 0, 0, 0, 1};
    std::printf("  run time == compile time (constexpr table entry %zu deg), bit for bit: %s\n", table_index,
                same ? "yes" : "NO");
    ok = ok && same;
  } else {
    std::printf("  (not a whole number of degrees: the compile-time table covers whole degrees only)\n");
  }
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const char* arg = argc > 1 ? argv[1] : "30";
  const parsed_angle p = parse(arg);
  if (!p.ok) {
    std::fprintf(stderr, "rotkit_demo: '%s' is not an angle; write e.g. 30, 30deg, 1.2rad, 0.25turn, 100grad\n", arg);
    return 2;
  }
  if (p.in_degrees) {
    const double n = p.deg.wrapped().value();  // exact, in [-180, 180)
    const bool whole = n == static_cast<double>(static_cast<long>(n));
    const std::size_t idx = whole ? static_cast<std::size_t>((static_cast<long>(n) + 360) % 360) : 0;
    std::printf("rotkit demo: theta = %.17g deg (normalised exactly to %.17g deg)\n\n", p.deg.value(), n);
    return show(p.deg, whole, idx);
  }
  std::printf("rotkit demo: theta = %.17g rad\n\n", p.rad.value());
  return show(p.rad, false, 0);
}
