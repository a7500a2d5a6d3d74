// Code-generation evidence for rotkit/frames.hpp: each rotkit_codegen_framed_<case> computes
// exactly what rotkit_codegen_plain_<case> computes, once with frame-typed values and once with
// the plain rotkit types. cmake/codegen_check.cmake compiles this file to assembly (-O2, the
// project's flags, GCC's identical-code folding off) and checks that the two functions of each
// pair have the same instructions once labels are renamed canonically (constants compared by
// value). Arguments are passed by pointer so that both functions see the same ABI. Not a test of
// its own: never compiled into an executable.
// covers: REQ-FRM-4
#include <rotkit/frames.hpp>
#include <rotkit/rotkit.hpp>

namespace rotkit_codegen {
struct world {};
struct body {};
struct sensor {};
struct camera {};
}  // namespace rotkit_codegen

namespace {
using rotkit_codegen::body;
using rotkit_codegen::camera;
using rotkit_codegen::sensor;
using rotkit_codegen::world;
using R3 = rotkit::rotation3<double>;
using V3 = rotkit::vec3<double>;
using Zf = rotkit::axis_rotation<rotkit::axis::z, float>;
using V3f = rotkit::vec3<float>;
template <class A, class B, class R>
using F = rotkit::framed<A, B, R>;
template <class Fr, class V>
using In = rotkit::vec_in<Fr, V>;
}  // namespace

extern "C" {

// The case: compose two rotation3<double>, apply the product to a vec3.
void rotkit_codegen_plain_compose_apply(const R3* a, const R3* b, const V3* v, V3* out) noexcept {
  *out = (*a * *b) * *v;
}
void rotkit_codegen_framed_compose_apply(const F<world, body, R3>* a, const F<body, sensor, R3>* b,
                                         const In<sensor, V3>* v, In<world, V3>* out) noexcept {
  *out = (*a * *b) * *v;
}

// A chain of three frames, applied step by step.
void rotkit_codegen_plain_chain_apply(const R3* a, const R3* b, const R3* c, const V3* v, V3* out) noexcept {
  *out = *a * (*b * (*c * *v));
}
void rotkit_codegen_framed_chain_apply(const F<world, body, R3>* a, const F<body, sensor, R3>* b,
                                       const F<sensor, camera, R3>* c, const In<camera, V3>* v,
                                       In<world, V3>* out) noexcept {
  *out = *a * (*b * (*c * *v));
}

// The inverse (transpose) applied: framed inverse() swaps the frames only.
void rotkit_codegen_plain_inverse_apply(const R3* a, const V3* v, V3* out) noexcept { *out = a->inverse() * *v; }
void rotkit_codegen_framed_inverse_apply(const F<world, body, R3>* a, const In<world, V3>* v,
                                         In<body, V3>* out) noexcept {
  *out = a->inverse() * *v;
}

// Same-axis float rotations: the composition stays an axis_rotation (cos, sin).
void rotkit_codegen_plain_axis_compose_apply(const Zf* a, const Zf* b, const V3f* v, V3f* out) noexcept {
  *out = (*a * *b) * *v;
}
void rotkit_codegen_framed_axis_compose_apply(const F<world, body, Zf>* a, const F<body, sensor, Zf>* b,
                                              const In<sensor, V3f>* v, In<world, V3f>* out) noexcept {
  *out = (*a * *b) * *v;
}

// Vector arithmetic in one frame.
double rotkit_codegen_plain_vector_ops(const V3* a, const V3* b, V3* out) noexcept {
  *out = rotkit::cross(*a, *b) * 2.0 - (*a + *b);
  return rotkit::dot(*a, *out) + rotkit::norm(*b);
}
double rotkit_codegen_framed_vector_ops(const In<world, V3>* a, const In<world, V3>* b, In<world, V3>* out) noexcept {
  *out = rotkit::cross(*a, *b) * 2.0 - (*a + *b);
  return rotkit::dot(*a, *out) + rotkit::norm(*b);
}

}  // extern "C"
