#include "validation/geometry.h"

#include <cmath>

#include "core/types.h"
#include "core/units.h"

namespace brisa::validation {

double fitted_circle_diameter(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 3 || x.size() != y.size()) return std::nan("");
  Mat3 A = Mat3::Zero();
  Vec3 b = Vec3::Zero();
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec3 row(x[i], y[i], 1.0);
    A += row * row.transpose();
    b -= row * (x[i] * x[i] + y[i] * y[i]);
  }
  if (std::abs(A.determinant()) < 1e-12) return std::nan("");
  const Vec3 p = A.ldlt().solve(b);  // D, E, F
  const double r2 = 0.25 * (p[0] * p[0] + p[1] * p[1]) - p[2];
  return r2 > 0.0 ? 2.0 * std::sqrt(r2) : std::nan("");
}

std::vector<double> unwrapped_heading_change(const std::vector<double>& heading_rad) {
  std::vector<double> out;
  double total = 0.0;
  for (std::size_t i = 0; i < heading_rad.size(); ++i) {
    if (i > 0) total += wrap_pi(heading_rad[i] - heading_rad[i - 1]);
    out.push_back(total);
  }
  return out;
}

}  // namespace brisa::validation
