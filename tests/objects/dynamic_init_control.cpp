// tests/objects/dynamic_init_control.cpp — what the no_init / rodata checks must reject (negative
// control): a table filled by a function that is not constexpr is dynamically initialised, so
// the object gets an initialiser (_GLOBAL__sub_I_..., an .init_array entry) and the table lands
// in writable .bss instead of .rodata.
#include <array>

namespace rotkit_objects {

std::array<float, 64> fill(float step) noexcept;  // defined elsewhere: not a constant expression

extern const std::array<float, 64> dynamic_table;
const std::array<float, 64> dynamic_table = fill(0.25f);

}  // namespace rotkit_objects
