#include "core/rotation.h"

#include <cmath>

#include "core/fast_trig.h"

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"  // Double4 in inline code (see fast_trig.h)
#endif

namespace brisa {

Mat3 rzyx(double phi, double theta, double psi) {
  return rzyx_from(std::cos(phi), std::sin(phi), std::cos(theta), std::sin(theta), std::cos(psi),
                   std::sin(psi));
}

Mat3 tzyx(double phi, double theta) {
  return tzyx_from(std::cos(phi), std::sin(phi), std::cos(theta), std::sin(theta));
}

Attitude attitude(double phi, double theta, double psi) {
  const SinCosOf<Double4> t = fast_sincos(Double4{phi, theta, psi, 0.0});
  const SinCos a{t.sin[0], t.cos[0]}, b{t.sin[1], t.cos[1]}, c{t.sin[2], t.cos[2]};
  return {rzyx_from(a.cos, a.sin, b.cos, b.sin, c.cos, c.sin), tzyx_from(a.cos, a.sin, b.cos, b.sin)};
}

}  // namespace brisa
