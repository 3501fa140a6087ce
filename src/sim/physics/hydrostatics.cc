#include "sim/physics/hydrostatics.h"

#include <algorithm>
#include <cmath>

#include "core/rotation.h"

namespace brisa {

double segment_area(double r, double h) {
  h = std::clamp(h, 0.0, r);
  const double d = r - h;
  return r * r * std::acos(d / r) - d * std::sqrt(std::max(0.0, 2.0 * r * h - h * h));
}


Vec3 hydrostatic_residual(const BoatModel& m, double z, double phi, double theta) {
  const Mat3 R = rzyx(phi, theta, 0.0);
  const Vec3 down_b = R.row(2).transpose();  // NED down in body axes
  Vec3 f = m.mass_kg * m.gravity * down_b;
  Vec3 moment = m.r_g.cross(f);
  for (int i = 0; i < m.n_strips; ++i) {
    const Vec3& r = m.strip_pos[static_cast<std::size_t>(i)];
    const double depth = z + R.row(2).dot(r);
    const Vec3 fb = -strip_buoyancy(m, depth) * down_b;
    f += fb;
    moment += r.cross(fb);
  }
  return {f.z(), moment.x(), moment.y()};
}

HydrostaticSolution solve_hydrostatic_equilibrium(const BoatModel& m) {
  HydrostaticSolution out;
  Vec3& x = out.z_phi_theta;
  x = Vec3(0.5 * m.strip_radius_m, 0.0, 0.0);
  const double tolerance = 1e-9 * m.mass_kg * m.gravity;
  for (int iter = 0; iter <= kHydrostaticIterations; ++iter) {
    const Vec3 r = hydrostatic_residual(m, x[0], x[1], x[2]);
    out.residual = r.norm();
    if (out.residual < tolerance) {
      out.converged = true;
      break;
    }
    if (iter == kHydrostaticIterations || !std::isfinite(out.residual)) break;
    Mat3 J;
    for (int j = 0; j < 3; ++j) {
      Vec3 xp = x;
      const double h = 1e-7;
      xp[j] += h;
      J.col(j) = (hydrostatic_residual(m, xp[0], xp[1], xp[2]) - r) / h;
    }
    Vec3 dx = J.fullPivLu().solve(-r);
    // damped step: keep the strips inside their valid immersion range
    const double lim = 0.25 * m.strip_radius_m;
    const double s = std::max({1.0, std::abs(dx[0]) / lim, std::abs(dx[1]) / 0.2, std::abs(dx[2]) / 0.2});
    x += dx / s;
  }
  return out;
}

Vec3 hydrostatic_equilibrium(const BoatModel& m) { return solve_hydrostatic_equilibrium(m).z_phi_theta; }

}  // namespace brisa
