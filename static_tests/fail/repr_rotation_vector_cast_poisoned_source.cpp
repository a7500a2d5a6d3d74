// A poisoned rotation vector (only rotkit's internal door makes one in a constant expression) is
// refused by rotation_cast with the error that names it.
// covers: REQ-RV-4
// expect: rotation_cast_error_source_is_poisoned_or_not_finite
#include <limits>
#include <rotkit/rotation_cast.hpp>

#ifdef ROTKIT_TWIN
constexpr float y = 0.5f;
#else
constexpr float y = std::numeric_limits<float>::quiet_NaN();
#endif
constexpr auto rv = rotkit::detail::access::unchecked(rotkit::vec3<float>{0, y, 0});
constexpr auto q = rotkit::rotation_cast<rotkit::quaternion<float>>(rv);
int main() { return q.w() > 0 ? 0 : 1; }
