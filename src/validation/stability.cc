// Static stability and natural periods in calm water: the righting arm
// GZ(phi) = -K(phi) / (m g) with the boat free in heave and pitch at each
// fixed heel (K: roll moment of gravity + buoyancy about the body origin,
// hydrostatic_residual), the angle of maximum GZ and of vanishing
// stability; and the heave, roll and pitch periods of free-decay runs
// against T = 2 pi sqrt((M_RB + M_A)_ii / C_ii), with the restoring
// coefficients C_ii = -dF_i/dx_i from the same hydrostatics (Fossen 2021,
// §4.2: undamped natural frequency omega = sqrt(C / (M + A))).
#include <cmath>
#include <string>

#include "core/units.h"
#include "sim/physics/hydrostatics.h"
#include "validation/experiments.h"

namespace brisa::validation {

namespace {

// Heave and pitch in equilibrium at a fixed heel: Newton on (Z, M) = 0.
Vec2 trim_at_heel(const BoatModel& m, double phi, Vec2 x) {
  for (int iter = 0; iter < 60; ++iter) {
    const Vec3 r = hydrostatic_residual(m, x[0], phi, x[1]);
    const Vec2 f(r[0], r[2]);
    if (f.norm() < 1e-9 * m.mass_kg * m.gravity) break;
    Eigen::Matrix2d J;
    const double h = 1e-7;
    for (int j = 0; j < 2; ++j) {
      Vec2 xp = x;
      xp[j] += h;
      const Vec3 rp = hydrostatic_residual(m, xp[0], phi, xp[1]);
      J.col(j) = (Vec2(rp[0], rp[2]) - f) / h;
    }
    Vec2 dx = J.fullPivLu().solve(-f);
    const double lim = std::max({1.0, std::abs(dx[0]) / (0.25 * m.strip_radius_m), std::abs(dx[1]) / 0.2});
    x += dx / lim;
  }
  return x;
}

// Restoring coefficient of dof i (0 heave, 1 roll, 2 pitch) at equilibrium.
double restoring(const BoatModel& m, const Vec3& eq, int i) {
  const double h = i == 0 ? 1e-4 : 1e-4;
  Vec3 a = eq, b = eq;
  a[i] += h;
  b[i] -= h;
  return -(hydrostatic_residual(m, a[0], a[1], a[2])[i] - hydrostatic_residual(m, b[0], b[1], b[2])[i]) / (2 * h);
}

// Mean period between upward zero crossings of x - x_eq; NaN with < 2.
double decay_period(const std::vector<Sample>& log, double (*f)(const Sample&), double eq) {
  std::vector<double> ups;
  for (std::size_t i = 1; i < log.size(); ++i) {
    const double a = f(log[i - 1]) - eq, b = f(log[i]) - eq;
    if (a < 0.0 && b >= 0.0) ups.push_back(log[i - 1].t_s + (log[i].t_s - log[i - 1].t_s) * (-a / (b - a)));
  }
  if (ups.size() < 2) return std::nan("");
  return (ups.back() - ups.front()) / static_cast<double>(ups.size() - 1);
}

std::string dof_name(int i) { return i == 0 ? "heave" : i == 1 ? "roll" : "pitch"; }

}  // namespace

Experiment stability(const Context& c) {
  Experiment e{"stability", "Static stability (GZ curve) and natural periods", "naval architecture; boat file", "",
               {}, {}, {}};
  const Scenario s = experiment_scenario(c, e.id);
  e.scenario = s.file;
  const BoatModel& m = *c.boat;
  const Vec3 eq = hydrostatic_equilibrium(m);

  Series gz{"GZ", {}, {}};
  Vec2 x(eq[0], eq[2]);
  double max_gz = -1e9, max_angle = 0.0, vanish = std::nan("");
  const double step = c.quick ? 5.0 : 2.5;
  for (double deg = 0.0; deg <= 180.0 + 1e-9; deg += step) {
    const double phi = eq[1] + deg2rad(deg);
    x = trim_at_heel(m, phi, x);
    const double arm = -hydrostatic_residual(m, x[0], phi, x[1])[1] / (m.mass_kg * m.gravity);
    gz.x.push_back(deg);
    gz.y.push_back(arm);
    if (arm > max_gz) max_gz = arm, max_angle = deg;
    if (deg > 0.0 && std::isnan(vanish) && arm <= 0.0) vanish = deg;
  }
  e.values = {{"max_gz", max_gz, "m"}, {"angle_of_max_gz", max_angle, "deg"},
              {"angle_of_vanishing_stability", std::isnan(vanish) ? 180.0 : vanish, "deg"}};
  double least_gz = INFINITY;  // the smallest GZ over 0 < heel <= 60 deg; a NaN stays (std::min keeps its first)
  for (std::size_t i = 1; i < gz.x.size(); ++i)
    if (gz.x[i] <= 60.0) least_gz = std::isnan(gz.y[i]) ? gz.y[i] : std::min(least_gz, gz.y[i]);
  e.checks.push_back(rule("stability.gz_positive_to_60deg", "core issue (no capsize at 30 kn: |roll| < 60 deg)",
                          least_gz, "m", "GZ > 0 for 0 < heel <= 60 deg (the smallest)", least_gz > 0.0));
  e.checks.push_back(in_range("stability.angle_of_max_gz", "naval architecture (max GZ of a ballasted keelboat)",
                              max_angle, "deg", 20.0, 120.0));

  // free decay from a displaced equilibrium, at rest in calm water, no wind
  Panel decay{"Free decay", "t [s]", "displacement from equilibrium [m, deg]", "line", {}};
  const Mat6 mass = m.m_rb + m.m_a;
  const int dof_index[3] = {2, 3, 4};  // heave, roll, pitch in eta / nu
  const double offset[3] = {0.03, deg2rad(8.0), deg2rad(2.0)};
  double (*const field[3])(const Sample&) = {[](const Sample& p) { return p.down_m; },
                                             [](const Sample& p) { return p.roll_rad; },
                                             [](const Sample& p) { return p.pitch_rad; }};
  for (int i = 0; i < 3; ++i) {
    const int k = dof_index[i];
    const double computed = kTwoPi * std::sqrt(mass(k, k) / restoring(m, eq, i));
    Simulator sim = make_sim(c, s, 0.0, 0.0);
    BoatState st = sim.state();
    st.eta[k] += offset[i];
    sim.reset(st);
    const auto log = run_logged(c, sim, s.duration_s, 0.01, [](const Simulator&, Actuation&) {});
    const double measured = decay_period(log, field[i], eq[i]);
    e.values.push_back({dof_name(i) + "_period_computed", computed, "s"});
    e.values.push_back({dof_name(i) + "_period_free_decay", measured, "s"});
    e.checks.push_back(in_range("stability." + dof_name(i) + "_period_ratio",
                                "Fossen 2021 §4.2 (uncoupled, undamped estimate)", measured / computed, "1", 0.8, 1.25));
    Series line{dof_name(i), {}, {}};
    const double scale = i == 0 ? 1.0 : rad2deg(1.0);
    for (const auto& p : log) line.x.push_back(p.t_s), line.y.push_back(scale * (field[i](p) - eq[i]));
    decay.series.push_back(line);
  }
  Panel curve{"Righting arm", "heel [deg]", "GZ [m]", "line", {gz}};
  e.panels = {curve, decay};
  return e;
}

}  // namespace brisa::validation
