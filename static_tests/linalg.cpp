// Compile-time suite: vec and mat (construction, products, transpose, determinant, equality).
// covers: REQ-API-7, REQ-API-8
#include <rotkit/mat.hpp>
#include <rotkit/vec.hpp>

#include <type_traits>

namespace {
using rotkit::mat;
using rotkit::mat2;
using rotkit::mat3;
using rotkit::vec;
using rotkit::vec2;
using rotkit::vec3;

// ---------------------------------------------------------------------------------------------
// Construction: exactly N (or R*C) values, row-major; none means zero
// ---------------------------------------------------------------------------------------------
constexpr vec3<double> a{1, 2, 3};
constexpr vec3<double> b{-2, 0.5, 4};
static_assert(a[0] == 1 && a[1] == 2 && a[2] == 3 && a.size() == 3);
static_assert(vec3<double>{} == vec3<double>{0, 0, 0});
static_assert(std::is_constructible_v<vec3<double>, double, double, double>);
static_assert(!std::is_constructible_v<vec3<double>, double, double>);
static_assert(!std::is_constructible_v<vec3<double>, double, double, double, double>);
static_assert(std::is_trivially_copyable_v<vec3<float>> && sizeof(vec3<float>) == 3 * sizeof(float));
constexpr mat3<double> M{1, 2, 3,  //
                         4, 5, 6,  //
                         7, 8, 10};
static_assert(M(0, 1) == 2 && M(1, 0) == 4 && M(2, 2) == 10);  // m(row, column), row-major
static_assert(M.rows() == 3 && M.cols() == 3);
static_assert(M.row(1) == vec3<double>{4, 5, 6} && M.col(1) == vec3<double>{2, 5, 8});
static_assert(!std::is_constructible_v<mat3<double>, double, double, double>);
static_assert(std::is_trivially_copyable_v<mat3<double>> && sizeof(mat3<double>) == 9 * sizeof(double));
static_assert(rotkit::from_rows(vec3<double>{1, 2, 3}, vec3<double>{4, 5, 6}, vec3<double>{7, 8, 10}) == M);

// ---------------------------------------------------------------------------------------------
// Vector algebra
// ---------------------------------------------------------------------------------------------
static_assert(a + b == vec3<double>{-1, 2.5, 7} && a - b == vec3<double>{3, 1.5, -1});
static_assert(2.0 * a == vec3<double>{2, 4, 6} && a * 2.0 == 2.0 * a && -a == vec3<double>{-1, -2, -3});
static_assert(rotkit::dot(a, b) == -2 + 1 + 12);
static_assert(rotkit::cross(a, b) == vec3<double>{2 * 4 - 3 * 0.5, 3 * -2 - 1 * 4, 1 * 0.5 - 2 * -2});
static_assert(rotkit::dot(rotkit::cross(a, b), a) == 0 && rotkit::dot(rotkit::cross(a, b), b) == 0);
static_assert(rotkit::cross(b, a) == -rotkit::cross(a, b));
static_assert(rotkit::norm(vec3<double>{2, 3, 6}) == 7 && rotkit::norm(vec2<float>{3, 4}) == 5);
static_assert(a != b && !(a != a));

// ---------------------------------------------------------------------------------------------
// Matrix algebra: products, transpose, identity, determinant
// ---------------------------------------------------------------------------------------------
constexpr auto I3 = rotkit::identity<double, 3>();
static_assert(I3 == mat3<double>{1, 0, 0, 0, 1, 0, 0, 0, 1});
static_assert(M * I3 == M && I3 * M == M);
static_assert(M * a == vec3<double>{1 + 4 + 9, 4 + 10 + 18, 7 + 16 + 30});  // row i . a
static_assert(M * a == vec3<double>{rotkit::dot(M.row(0), a), rotkit::dot(M.row(1), a), rotkit::dot(M.row(2), a)});
static_assert(rotkit::transpose(M) == mat3<double>{1, 4, 7, 2, 5, 8, 3, 6, 10});
static_assert(rotkit::transpose(rotkit::transpose(M)) == M);
static_assert(M * M == mat3<double>{30, 36, 45, 66, 81, 102, 109, 134, 169});
static_assert(rotkit::transpose(M * rotkit::transpose(M)) == M * rotkit::transpose(M));
static_assert(rotkit::determinant(M) == -3);
static_assert(rotkit::determinant(I3) == 1 && rotkit::determinant(mat2<double>{1, 2, 3, 4}) == -2);
static_assert(rotkit::determinant(mat3<double>{-1, 0, 0, 0, 1, 0, 0, 0, 1}) == -1);
constexpr mat<double, 2, 3> A{1, 2, 3, 4, 5, 6};
static_assert(std::is_same_v<decltype(A * rotkit::transpose(A)), mat2<double>>);
static_assert(A * rotkit::transpose(A) == mat2<double>{14, 32, 32, 77});
static_assert(A * a == vec2<double>{14, 32});
static_assert(M + M == M * 2.0 && M - M == mat3<double>{});
// -0 equals +0; NaN equals nothing
static_assert(vec2<double>{-0.0, 0.0} == vec2<double>{0.0, -0.0});
static_assert(vec2<double>{std::numeric_limits<double>::quiet_NaN(), 0} !=
              vec2<double>{std::numeric_limits<double>::quiet_NaN(), 0});

}  // namespace
