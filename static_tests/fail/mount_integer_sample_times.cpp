// An int16 sample cannot be rotated by operator*: -(-32768) does not fit, so the message names the
// two forms to choose from.
// covers: REQ-MNT-4
// expect-gcc: use of deleted function .*signed_permutation_times_integer_sample_use_apply_saturating_or_apply_widening
// expect-clang: deleted operator .\*.: rotkit: signed_permutation \* an integer vector: use apply_saturating or apply_widening
#include <rotkit/board_orientation.hpp>

#include <cstdint>

constexpr rotkit::vec3<std::int16_t> raw{1, -32768, 3};
#ifdef ROTKIT_TWIN
constexpr auto body = rotkit::board::yaw_90.apply_saturating(raw);
#else
constexpr auto body = rotkit::board::yaw_90 * raw;
#endif
int main() { return body[0] == 32767 ? 0 : 1; }
