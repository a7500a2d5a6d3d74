// Compile-time tests of rotkit::detail::literal_value (include/rotkit/detail/parse_literal.hpp):
// the value of a numeric literal from its characters, correctly rounded to float / double.
// Wherever possible the expected value is the compiler's own conversion of the same spelling
// (correctly rounded on GCC and Clang) or an exact hex float. The brute-force counterpart is
// tools/literal_check/gen.py.
// covers: REQ-API-5, REQ-DET-5
#include <rotkit/detail/parse_literal.hpp>

#include <cstdint>
#include <limits>

#include "test_tools.h"

namespace {
using rotkit_test::bits_of;
using rotkit_test::same_bits;

using rotkit::detail::literal_value;

// The characters of a literal reach these exactly as they reach rotkit's angle literals.
template <char... Cs>
constexpr double operator""_tdbl() {
  return literal_value<double, Cs...>;
}
template <char... Cs>
constexpr float operator""_tflt() {
  return literal_value<float, Cs...>;
}

using dlim = std::numeric_limits<double>;
using flim = std::numeric_limits<float>;

}  // namespace

// ============================================================================================
// The spelled characters, as in the literal operator template
// ============================================================================================

static_assert(literal_value<double, '0', '.', '1'> == 0.1);
static_assert(literal_value<float, '0', '.', '1'> == 0.1f);
static_assert(literal_value<double, '9', '0'> == 90.0);
static_assert(literal_value<double, '3', '0'> == 30.0);
static_assert(literal_value<double, '1', '.', '5'> == 1.5);
static_assert(same_bits(literal_value<double, '1', 'e', '-', '3'>, 1e-3));

// ============================================================================================
// Decimal floating spellings: compared with the compiler's conversion of the same spelling
// ============================================================================================

static_assert(same_bits(0.1_tdbl, 0.1));
static_assert(same_bits(0.1_tflt, 0.1f));
static_assert(same_bits(1.5_tdbl, 1.5));
static_assert(same_bits(.5_tdbl, .5));
static_assert(same_bits(5._tdbl, 5.));
static_assert(same_bits(1e0_tdbl, 1e0));
static_assert(same_bits(1e10_tdbl, 1e10));
static_assert(same_bits(1.5E-3_tdbl, 1.5E-3));
static_assert(same_bits(1e+3_tdbl, 1e+3));
static_assert(same_bits(1e-3_tdbl, 1e-3));
static_assert(same_bits(0.3_tdbl, 0.3));
static_assert(same_bits(0.3_tflt, 0.3f));
static_assert(same_bits(123.456e-7_tdbl, 123.456e-7));
static_assert(same_bits(0.000001_tflt, 0.000001f));
static_assert(same_bits(6.02214076e23_tdbl, 6.02214076e23));
static_assert(same_bits(6.02214076e23_tflt, 6.02214076e23f));
static_assert(same_bits(1e22_tdbl, 1e22));
static_assert(same_bits(1e23_tdbl, 1e23));  // not exact: 1e23 lies between two doubles
static_assert(same_bits(8.589973e9_tflt, 8.589973e9f));
static_assert(same_bits(1e-0000000000000000000000000300_tdbl, 1e-300));  // leading zeros in the exponent
static_assert(same_bits(0.0000000000000000000000000000000000000000000000000001e52_tdbl, 1.0));
static_assert(same_bits(1000000000000000000000000000000000000000e-40_tdbl, 0.1));
static_assert(same_bits(00012.5_tdbl, 12.5));  // leading zeros: decimal, not octal, with a point
static_assert(same_bits(09.5e0_tdbl, 9.5));
static_assert(same_bits(0e0_tdbl, 0.0));

// ============================================================================================
// Integer spellings: decimal, octal, hex, binary, separators
// ============================================================================================

static_assert(same_bits(90_tdbl, 90.0));
static_assert(same_bits(0_tdbl, 0.0));
static_assert(same_bits(0_tflt, 0.0f));
static_assert(same_bits(00_tdbl, 0.0));
static_assert(same_bits(017_tdbl, 15.0));
static_assert(same_bits(0'17_tdbl, 15.0));
static_assert(same_bits(0777_tflt, 511.0f));
static_assert(same_bits(0x1F_tdbl, 31.0));
static_assert(same_bits(0X1f_tdbl, 31.0));
static_assert(same_bits(0xDeadBeef_tdbl, 3735928559.0));
static_assert(same_bits(0b101_tdbl, 5.0));
static_assert(same_bits(0B1'0'1_tflt, 5.0f));
static_assert(same_bits(1'000_tdbl, 1000.0));
static_assert(same_bits(1'000'000_tflt, 1000000.0f));
static_assert(same_bits(18446744073709551615_tdbl, 0x1p64));  // 2^64 - 1 rounds up to 2^64
static_assert(same_bits(0xFFFFFFFFFFFFFFFF_tdbl, 0x1p64));
static_assert(same_bits(0xFFFFFFFFFFFFFFFFFFFF_tdbl, 0x1p80));  // wider than any integer type
static_assert(same_bits(0x1'0000'0000'0000'0001_tdbl, 0x1p64));
static_assert(same_bits(340282366920938463463374607431768211457_tdbl, 0x1p128));   // 2^128 + 1
static_assert(same_bits(170141183460469231731687303715884105729_tflt, 0x1p127f));  // 2^127 + 1
static_assert(same_bits(0b1111111111111111111111111_tflt, 0x1p25f));               // 25 ones: rounds up
static_assert(same_bits(01777777777777777777777_tdbl, 0x1p64));                    // 2^64 - 1 in octal

// ============================================================================================
// Hex floating spellings
// ============================================================================================

static_assert(same_bits(0x1.8p3_tdbl, 12.0));
static_assert(same_bits(0x.8P-1_tdbl, 0.25));
static_assert(same_bits(0x1p-2_tflt, 0.25f));
static_assert(same_bits(0X1.921FB54442D18P1_tdbl, 0X1.921FB54442D18P1));
static_assert(same_bits(0x1.921fb6p1_tflt, 0x1.921fb6p1f));
static_assert(same_bits(0x1.fffffffffffffp1023_tdbl, dlim::max()));
static_assert(same_bits(0x1p-1074_tdbl, dlim::denorm_min()));
static_assert(same_bits(0x1p-149_tflt, flim::denorm_min()));
static_assert(same_bits(0x1.fffffffffffff8p0_tdbl, 2.0));                           // halfway, odd: up to 2
static_assert(same_bits(0x1.00000000000008p0_tdbl, 1.0));                           // halfway, even: down
static_assert(same_bits(0x1.00000000000008000000001p0_tdbl, 0x1.0000000000001p0));  // just above
static_assert(same_bits(0x1.000001p0_tflt, 1.0f));                                  // float halfway, even
static_assert(same_bits(0x1.000003p0_tflt, 0x1.000004p0f));                         // float halfway, odd
static_assert(same_bits(0x1.ffffffp0_tflt, 2.0f));
static_assert(same_bits(0x1.0000000000001p-1074_tdbl, dlim::denorm_min()));  // subnormal: rounds
static_assert(same_bits(0x1.8p-1074_tdbl, 0x1p-1073));                       // 1.5 * denorm_min: halfway, odd -> 2
static_assert(same_bits(0x0.0000000000000000000000001p0_tdbl, 0x1p-100));
static_assert(same_bits(0x0p0_tdbl, 0.0));
static_assert(same_bits(0x1'0.0'1p+0_tdbl, 0x10.01p0));

// ============================================================================================
// Halfway cases: round to nearest, ties to even
// ============================================================================================

static_assert(same_bits(9007199254740993_tdbl, 9007199254740992.0));  // 2^53 + 1: tie, down to even
static_assert(same_bits(9007199254740995_tdbl, 9007199254740996.0));  // 2^53 + 3: tie, up to even
static_assert(same_bits(9007199254740993.0000000000000000000001_tdbl, 9007199254740994.0));
static_assert(same_bits(9007199254740992.9999999999999999999999_tdbl, 9007199254740992.0));
static_assert(same_bits(9007199254740991.5_tdbl, 9007199254740992.0));  // tie below 2^53: to 2^53
static_assert(same_bits(16777217_tflt, 16777216.0f));
static_assert(same_bits(16777219_tflt, 16777220.0f));
static_assert(same_bits(16777217.000000000001_tflt, 16777218.0f));
static_assert(same_bits(0.5000000000000000555111512312578270211815834045410156250_tdbl, 0.5));
static_assert(same_bits(1.00000000000000011102230246251565404236316680908203125_tdbl, 1.0));  // tie
// One rounding, not two: the value is a hair above the tie 1 + 2^-53. Rounded first to an x87
// extended-precision value (64-bit significand) it would become the tie itself, then round to even,
// 1.0: wrong.
static_assert(same_bits(1.000000000000000111022302462515654042363166809082031250001_tdbl, 0x1.0000000000001p0));
// Likewise for float: via double, 1 + 2^-24 + 1.3e-19 becomes the tie 1 + 2^-24, then 1.0f.
static_assert(same_bits(1.00000005960464477550_tflt, 0x1.000002p0f));
static_assert(same_bits(1.00000005960464477550_tflt, 1.00000005960464477550f));

// ============================================================================================
// Results that round to a power of two
// ============================================================================================

static_assert(same_bits(1.99999999999999999_tdbl, 2.0));
static_assert(same_bits(0.99999999999999999999_tdbl, 1.0));
static_assert(same_bits(1.9999999999999999_tdbl, 1.9999999999999999));
static_assert(same_bits(1.99999999_tflt, 2.0f));
static_assert(same_bits(4294967295.9999999_tflt, 0x1p32f));
static_assert(same_bits(9.999999999999999999e99_tdbl, 1e100));

// ============================================================================================
// Range edges: largest, smallest normal, subnormals, smallest subnormal
// ============================================================================================

static_assert(same_bits(1.7976931348623157e308_tdbl, dlim::max()));
static_assert(same_bits(1.7976931348623158e308_tdbl, dlim::max()));  // below the overflow threshold
static_assert(same_bits(
    179769313486231570000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000_tdbl,
    dlim::max()));  // 309 digits
static_assert(same_bits(2.2250738585072014e-308_tdbl, dlim::min()));
static_assert(same_bits(2.2250738585072011e-308_tdbl, 2.2250738585072011e-308));  // subnormal
static_assert(same_bits(2.2250738585072012e-308_tdbl, 2.2250738585072012e-308));  // rounds to min()
static_assert(same_bits(2.2250738585072012e-308_tdbl, dlim::min()));
static_assert(same_bits(4.9406564584124654e-324_tdbl, dlim::denorm_min()));
static_assert(same_bits(4.9406564584124654e-324_tdbl, 4.9406564584124654e-324));
static_assert(same_bits(2.4703282292062328e-324_tdbl, dlim::denorm_min()));  // just above half of it
static_assert(same_bits(3e-324_tdbl, dlim::denorm_min()));
static_assert(same_bits(7.4e-324_tdbl, dlim::denorm_min()));  // below 1.5 * denorm_min = 7.41e-324
static_assert(same_bits(7.5e-324_tdbl, 0x1p-1073));
static_assert(same_bits(1e-310_tdbl, 1e-310));
static_assert(same_bits(1e-320_tdbl, 1e-320));
static_assert(same_bits(1e-300_tdbl, 1e-300));
static_assert(same_bits(1e308_tdbl, 1e308));
static_assert(same_bits(3.4028234663852886e38_tflt, flim::max()));
static_assert(same_bits(3.4028234663852886e38_tflt, 3.4028234663852886e38f));
static_assert(same_bits(3.4028235677973366e38_tflt, flim::max()));  // below the overflow threshold
static_assert(same_bits(1.17549435e-38_tflt, flim::min()));
static_assert(same_bits(1.4012984643e-45_tflt, flim::denorm_min()));
static_assert(same_bits(1.4012984643e-45_tflt, 1.4012984643e-45f));
static_assert(same_bits(7.0064923216240862e-46_tflt, flim::denorm_min()));  // just above half of it
static_assert(same_bits(1e-40_tflt, 1e-40f));

// ============================================================================================
// Many digits
// ============================================================================================

// 40 digits of pi, and more: the double / float nearest pi.
static_assert(same_bits(3.141592653589793238462643383279502884197_tdbl, 0x1.921fb54442d18p1));
static_assert(same_bits(3.141592653589793238462643383279502884197_tflt, 0x1.921fb6p1f));
static_assert(same_bits(
    3.14159265358979323846264338327950288419716939937510582097494459230781640628620899862803482534211706798214808651_tdbl,
    3.141592653589793));
static_assert(same_bits(
    2.718281828459045235360287471352662497757247093699959574966967627724076630353547594571382178525166427_tdbl,
    2.718281828459045235360287471352662497757247093699959574966967627724076630353547594571382178525166427));
static_assert(same_bits(0.1000000000000000055511151231257827021181583404541015625_tdbl, 0.1));  // exact
static_assert(same_bits(0.100000000000000005551115123125782702118158340454101562499999999999999_tdbl, 0.1));

// The exact midpoint between min() and its successor (768 significant digits): ties to even.
static_assert(same_bits(
    2.22507385850720163012305563795567615250361241457301801308322872404958664760675944619203679411688695321398552054903200090343478188441232557218436756334761702051817599892294139362996674259828589999483014897143355557856769327930601597818316214242506796246078529588519927249357768832073249247992481686923224716596493432925878395010225097395757951057160073834364573849432419299709217920738991976169431413149717326525502008499797367678374315520581880443916381057236779117517775622749741380425338708447819365553307386742083452616251302946202273010905482006765402020154711200202813970014157525912344017736224427371246815175018974555997865323425588621961151633592416795802960447706494647018477736093430045142168360701364747951396213837722826145437693412532098591327667236328125e-308_tdbl,
    dlim::min()));
// The same with "0...01" appended (809 digits: beyond the 800 kept ones, sticky digit): up.
static_assert(same_bits(
    2.2250738585072016301230556379556761525036124145730180130832287240495866476067594461920367941168869532139855205490320009034347818844123255721843675633476170205181759989229413936299667425982858999948301489714335555785676932793060159781831621424250679624607852958851992724935776883207324924799248168692322471659649343292587839501022509739575795105716007383436457384943241929970921792073899197616943141314971732652550200849979736767837431552058188044391638105723677911751777562274974138042533870844781936555330738674208345261625130294620227301090548200676540202015471120020281397001415752591234401773622442737124681517501897455599786532342558862196115163359241679580296044770649464701847773609343004514216836070136474795139621383772282614543769341253209859132766723632812500000000000000000000000000000000000000001e-308_tdbl,
    0x1.0000000000001p-1022));
// Just below the midpoint, 818 digits: down.
static_assert(same_bits(
    2.2250738585072016301230556379556761525036124145730180130832287240495866476067594461920367941168869532139855205490320009034347818844123255721843675633476170205181759989229413936299667425982858999948301489714335555785676932793060159781831621424250679624607852958851992724935776883207324924799248168692322471659649343292587839501022509739575795105716007383436457384943241929970921792073899197616943141314971732652550200849979736767837431552058188044391638105723677911751777562274974138042533870844781936555330738674208345261625130294620227301090548200676540202015471120020281397001415752591234401773622442737124681517501897455599786532342558862196115163359241679580296044770649464701847773609343004514216836070136474795139621383772282614543769341253209859132766723632812499999999999999999999999999999999999999999999999999e-308_tdbl,
    dlim::min()));

// ============================================================================================
// Digit separators
// ============================================================================================

static_assert(same_bits(3.141'592'653'589'793_tdbl, 3.141592653589793));
static_assert(same_bits(0.000'000'1_tflt, 0.0000001f));
static_assert(same_bits(1e1'0_tdbl, 1e10));
static_assert(same_bits(1'2'3'4.5'6e-1'2_tdbl, 1234.56e-12));
static_assert(same_bits(9'007'199'254'740'993_tdbl, 9007199254740992.0));

// ============================================================================================
// Zero
// ============================================================================================

static_assert(same_bits(0.0_tdbl, 0.0));
static_assert(same_bits(.0_tflt, 0.0f));
static_assert(same_bits(0.000e-400_tdbl, 0.0));  // zero is never out of range
static_assert(same_bits(0x0.0p99999_tdbl, 0.0));
static_assert(same_bits(0b0_tflt, 0.0f));
