// Small geometry helpers of the manoeuvre analysis.
#pragma once

#include <vector>

namespace brisa::validation {

/// Least-squares circle through points (Kasa fit: x^2 + y^2 + D x + E y + F = 0);
/// returns the diameter, NaN for fewer than 3 points or collinear ones.
double fitted_circle_diameter(const std::vector<double>& x, const std::vector<double>& y);

/// Heading change since the first sample, unwrapped [rad].
std::vector<double> unwrapped_heading_change(const std::vector<double>& heading_rad);

}  // namespace brisa::validation
