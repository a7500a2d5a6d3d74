// Negative control for COMPARE=arithmetic of cmake/codegen_check.cmake (run with EXPECT=different):
// pairs whose floating-point arithmetic differs must be reported as different.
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

// A multiplication vs an addition of the same value.
double rotkit_codegen_plain_operation(const V3* a) noexcept { return (*a)[0] * 3.0; }
double rotkit_codegen_framed_operation(const V3* a) noexcept { return (*a)[0] + 3.0; }

}  // extern "C"
