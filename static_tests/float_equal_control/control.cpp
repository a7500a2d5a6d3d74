// Must be reported by the -Wfloat-equal check (static.float_equal_negative_control).
#include "include/rotkit/plain_compare.hpp"
static_assert(plain_is_zero(0.0));
int main() { return 0; }
