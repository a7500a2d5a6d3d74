// A cast whose result is not finite in the target type (1e308 turns is 6.3e308 radians) is a
// compile error in a constant expression. Clang reaches rotation_cast's check, which names it;
// GCC stops earlier, at the overflow of the unit conversion itself (a floating-point overflow is
// never a constant expression there).
// covers: REQ-BAD-11, REQ-REP-13
// expect-clang: rotation_cast_error_result_is_not_finite_in_the_target_type
// expect-gcc: is not a constant expression
#include <rotkit/rotation_cast.hpp>

#ifdef ROTKIT_TWIN
constexpr double turns_value = 0.25;
#else
constexpr double turns_value = 1e308;
#endif
constexpr rotkit::axis_angle<double, rotkit::turn> source{rotkit::vec3<double>{0, 0, 1}, rotkit::turns<double>{turns_value}};
constexpr auto r = rotkit::rotation_cast<rotkit::axis_angle<double>>(source);
int main() { return r.angle().value() > 0 ? 0 : 1; }
