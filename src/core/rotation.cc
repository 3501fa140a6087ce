#include "core/rotation.h"

#include <cmath>

#include "core/fast_trig.h"

namespace brisa {

namespace {

Mat3 rzyx_from(double cphi, double sphi, double cth, double sth, double cpsi, double spsi) {
  Mat3 r;
  r << cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth,
       spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi,
       -sth, cth * sphi, cth * cphi;
  return r;
}

Mat3 tzyx_from(double cphi, double sphi, double cth, double sth) {
  Mat3 t;
  t << 1.0, sphi * sth / cth, cphi * sth / cth,
       0.0, cphi, -sphi,
       0.0, sphi / cth, cphi / cth;
  return t;
}

}  // namespace

Mat3 rzyx(double phi, double theta, double psi) {
  return rzyx_from(std::cos(phi), std::sin(phi), std::cos(theta), std::sin(theta), std::cos(psi),
                   std::sin(psi));
}

Mat3 tzyx(double phi, double theta) {
  return tzyx_from(std::cos(phi), std::sin(phi), std::cos(theta), std::sin(theta));
}

Attitude attitude(double phi, double theta, double psi) {
  const SinCos a = fast_sincos(phi), b = fast_sincos(theta), c = fast_sincos(psi);
  return {rzyx_from(a.cos, a.sin, b.cos, b.sin, c.cos, c.sin), tzyx_from(a.cos, a.sin, b.cos, b.sin)};
}

}  // namespace brisa
