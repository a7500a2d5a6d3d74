// Negative control for cmake/codegen_check.cmake (run with EXPECT=different): pairs that compute
// the same values in different ways must be reported as different, so that a comparison that
// always succeeded (say, after a change in the assembly format) would be noticed.
// covers: REQ-FRM-4
#include <rotkit/rotkit.hpp>

namespace {
using R3 = rotkit::rotation3<double>;
using V3 = rotkit::vec3<double>;
}  // namespace

extern "C" {

// Compose then apply (27 + 9 multiplications) vs apply twice (9 + 9).
void rotkit_codegen_plain_association(const R3* a, const R3* b, const V3* v, V3* out) noexcept {
  *out = (*a * *b) * *v;
}
void rotkit_codegen_framed_association(const R3* a, const R3* b, const V3* v, V3* out) noexcept {
  *out = *a * (*b * *v);
}

// The same instructions on different operands: only the registers or offsets differ.
double rotkit_codegen_plain_operand(const V3* a) noexcept { return (*a)[0] * 2.0; }
double rotkit_codegen_framed_operand(const V3* a) noexcept { return (*a)[1] * 2.0; }

}  // extern "C"
