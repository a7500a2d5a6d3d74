// firmware/negative_control.cpp — what the float-only object check must reject (test
// fw.objects.negative_control): a float function that computes in double (soft-double helpers
// __aeabi_f2d, __aeabi_dmul, __aeabi_d2f on a single-precision FPU) and calls libm (sin, sqrtf).
// The conversions are explicit, so it is -Wdouble-promotion clean: the check sees what the
// warning cannot.
#include <math.h>

extern "C" float rotkit_fw_negative_control(float x) {
  const double wide = static_cast<double>(x) * 3.0;
  return static_cast<float>(sin(wide)) + sqrtf(x);
}
