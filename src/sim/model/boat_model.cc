#include "sim/model/boat_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/rotation.h"
#include "core/units.h"

namespace brisa {

double BoatModel::thrust(int level) const {
  level = std::clamp(level, -propeller_max_level, propeller_max_level);
  return propeller_thrust[static_cast<std::size_t>(level + propeller_max_level)];
}

namespace {

Mat3 element_inertia(const std::array<double, 6>& i) {
  // [Ixx Iyy Izz Ixy Ixz Iyz], tensor with -products off the diagonal
  Mat3 m;
  m << i[0], -i[3], -i[4],
       -i[3], i[1], -i[5],
       -i[4], -i[5], i[2];
  return m;
}

void check_table(const FoilTable& t, const std::string& key, const std::string& file,
                 std::vector<Diagnostic>& out) {
  const auto n = t.angle_deg.size();
  if (n < 2) {
    out.push_back({file, 0, key + ".angle_deg", std::to_string(n) + " values", "needs >= 2 angles"});
    return;
  }
  if (t.cl.size() != n || t.cd.size() != n)
    out.push_back({file, 0, key, "", "angle_deg, cl and cd must have the same length (" +
                                         std::to_string(n) + ")"});
  if (t.angle_deg.front() != 0.0 || t.angle_deg.back() != 180.0)
    out.push_back({file, 0, key + ".angle_deg", "", "must run from 0 to 180 deg"});
  for (std::size_t i = 1; i < n; ++i)
    if (!(t.angle_deg[i] > t.angle_deg[i - 1])) {
      out.push_back({file, 0, key + ".angle_deg", std::to_string(t.angle_deg[i]),
                     "must be strictly increasing"});
      break;
    }
}

FoilCoefficients resample(const FoilTable& t) {
  FoilCoefficients c;
  std::size_t j = 0;
  for (int deg = 0; deg < FoilCoefficients::kN; ++deg) {
    const double x = deg;
    while (j + 2 < t.angle_deg.size() && t.angle_deg[j + 1] < x) ++j;
    const double x0 = t.angle_deg[j], x1 = t.angle_deg[j + 1];
    const double f = std::clamp((x - x0) / (x1 - x0), 0.0, 1.0);
    c.cl[deg] = t.cl[j] + f * (t.cl[j + 1] - t.cl[j]);
    c.cd[deg] = t.cd[j] + f * (t.cd[j + 1] - t.cd[j]);
  }
  return c;
}

std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// A physical inertia tensor: principal moments >= 0 (to 1e-6 of the
// largest), none larger than the sum of the other two (triangle
// inequality), to 1 % of the largest: the input's rounding (the E-Boat's
// rudder is a flat plate, Iyy = Ixx + Izz, whose three-digit moments break
// the equality by 0.05 %).
void check_element_inertia(const MassElement& e, std::size_t index, const std::string& file,
                           std::vector<Diagnostic>& out) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(element_inertia(e.inertia_kgm2), Eigen::EigenvaluesOnly);
  const Vec3 l = eig.eigenvalues();  // ascending
  const double tol = 1e-2 * std::abs(l[2]);
  std::string rule;
  if (!(l[0] >= -1e-6 * std::abs(l[2]))) rule = "a principal moment is negative (" + short_number(l[0]) + " kg m^2)";
  else if (!(l[2] <= l[0] + l[1] + tol))
    rule = "principal moments " + short_number(l[0]) + ", " + short_number(l[1]) + ", " + short_number(l[2]) +
           " break the triangle inequality (no body has one moment above the sum of the other two)";
  if (rule.empty()) return;
  std::string value = "[";
  for (std::size_t k = 0; k < e.inertia_kgm2.size(); ++k) value += (k ? ", " : "") + short_number(e.inertia_kgm2[k]);
  out.push_back({file, 0, "mass_elements[" + std::to_string(index) + "].inertia_kgm2", value + "]", rule});
}

Foil make_foil(const FoilParams& p) {
  return {0.5 * p.fluid_density_kgm3 * p.area_m2, resample(p.table)};
}

}  // namespace

BoatModel compile_boat_model(const BoatParams& p, const std::string& file) {
  std::vector<Diagnostic> errs;
  if (p.mass_elements.empty()) errs.push_back({file, 0, "mass_elements", "", "needs >= 1 element"});
  check_table(p.sail.foil.table, "sail.foil.table", file, errs);
  check_table(p.rudder.foil.table, "rudder.foil.table", file, errs);
  check_table(p.keel.foil.table, "keel.foil.table", file, errs);
  const auto n_thrust = 2 * static_cast<std::size_t>(std::max(p.propeller.max_level, 0)) + 1;
  if (p.propeller.max_level >= 0 && p.propeller.thrust_n.size() != n_thrust)
    errs.push_back({file, 0, "propeller.thrust_n", std::to_string(p.propeller.thrust_n.size()) + " values",
                    "needs 2 max_level + 1 = " + std::to_string(n_thrust) + " values"});
  for (std::size_t i = 0; i < p.mass_elements.size(); ++i) check_element_inertia(p.mass_elements[i], i, file, errs);
  constexpr std::size_t kThrustSlots = std::tuple_size_v<decltype(BoatModel::propeller_thrust)>;
  if (p.propeller.max_level < 0 || n_thrust > kThrustSlots)
    errs.push_back({file, 0, "propeller.max_level", std::to_string(p.propeller.max_level),
                    "must be 0 .. " + std::to_string((kThrustSlots - 1) / 2)});
  if (p.hydrostatics.strips_per_side < 1)
    errs.push_back({file, 0, "hydrostatics.strips_per_side", std::to_string(p.hydrostatics.strips_per_side),
                    "must be >= 1"});
  if (2 * p.hydrostatics.strips_per_side > BoatModel::kMaxStrips)
    errs.push_back({file, 0, "hydrostatics.strips_per_side", std::to_string(p.hydrostatics.strips_per_side),
                    "must be <= " + std::to_string(BoatModel::kMaxStrips / 2)});
  const SensorParams& sp = p.sensors;
  if (!(sp.ray_scanner_min_range_m < sp.ray_scanner_max_range_m))
    errs.push_back({file, 0, "sensors.ray_scanner_min_range_m", short_number(sp.ray_scanner_min_range_m),
                    "must be < sensors.ray_scanner_max_range_m (" + short_number(sp.ray_scanner_max_range_m) + ")"});
  if (!errs.empty()) throw InputError(std::move(errs));

  BoatModel m;
  m.params = p;

  // lumped rigid body: mass, CG, inertia about the origin (parallel axes)
  double mass = 0.0;
  Vec3 first_moment = Vec3::Zero();
  Mat3 inertia_o = Mat3::Zero();
  for (const auto& e : p.mass_elements) {
    mass += e.mass_kg;
    first_moment += e.mass_kg * e.cg_m;
    const Mat3 s = skew(e.cg_m);
    inertia_o += element_inertia(e.inertia_kgm2) - e.mass_kg * s * s;
  }
  m.mass_kg = mass;
  m.r_g = first_moment / mass;
  m.inertia_o = inertia_o;

  // M_RB about the origin (Fossen 2021, Ch. 3)
  const Mat3 s_rg = skew(m.r_g);
  m.m_rb.setZero();
  m.m_rb.topLeftCorner<3, 3>() = mass * Mat3::Identity();
  m.m_rb.topRightCorner<3, 3>() = -mass * s_rg;
  m.m_rb.bottomLeftCorner<3, 3>() = mass * s_rg;
  m.m_rb.bottomRightCorner<3, 3>() = inertia_o;
  m.m_a.setZero();
  for (int i = 0; i < 6; ++i) m.m_a(i, i) = p.hull.added_mass[static_cast<std::size_t>(i)];
  // positive definite, not by rounding: the smallest eigenvalue above 1e-9 of the largest
  const Eigen::SelfAdjointEigenSolver<Mat6> mass_eig(m.m_rb + m.m_a, Eigen::EigenvaluesOnly);
  if (mass_eig.info() != Eigen::Success || !(mass_eig.eigenvalues()[0] > 1e-9 * mass_eig.eigenvalues()[5]))
    throw InputError({{file, 0, "mass_elements", "",
                       "M_RB + M_A is not positive definite (the elements' inertia and hull.added_mass leave a "
                       "direction without mass)"}});
  m.m_inv = (m.m_rb + m.m_a).inverse();

  for (int i = 0; i < 6; ++i) {
    m.d_lin[i] = p.hull.linear_damping[static_cast<std::size_t>(i)];
    m.d_quad[i] = p.hull.quadratic_damping[static_cast<std::size_t>(i)];
  }
  m.astern_surge_factor = p.hull.astern_surge_damping_factor;
  m.added_mass_coriolis = p.hull.added_mass_coriolis;

  // strip grid (paper Fig. 9): rows at +-W/2, strip centres x_j = ((j - 0.5)/N - 0.5) L
  const auto& h = p.hydrostatics;
  const int n = h.strips_per_side;
  m.n_strips = 2 * n;
  int k = 0;
  for (int row = 0; row < 2; ++row) {
    const double y = (row == 0 ? -0.5 : 0.5) * h.grid_width_m;
    for (int j = 1; j <= n; ++j) {
      const double x = ((j - 0.5) / n - 0.5) * h.grid_length_m;
      m.strip_pos[static_cast<std::size_t>(k++)] = h.grid_center_m + Vec3(x, y, -h.strip_radius_m);
    }
  }
  m.strip_length_m = h.grid_length_m / n;
  m.strip_radius_m = h.strip_radius_m;
  m.gravity = h.gravity_mps2;
  m.rho_water = h.water_density_kgm3;
  m.rho_g_water = h.water_density_kgm3 * h.gravity_mps2;
  // it floats: the weight within the buoyancy of the strips fully immersed (half discs, A = pi R^2 / 2)
  const double weight = m.mass_kg * m.gravity;
  const double full_buoyancy =
      m.n_strips * m.rho_g_water * m.strip_length_m * m.strip_radius_m * m.strip_radius_m * (0.5 * kPi);
  if (!(weight < full_buoyancy))
    throw InputError({{file, 0, "mass_elements", short_number(m.mass_kg) + " kg",
                       "the boat sinks: its weight " + short_number(weight) + " N exceeds the buoyancy of its " +
                           std::to_string(m.n_strips) + " hydrostatics strips fully immersed (" +
                           short_number(full_buoyancy) + " N)"}});

  m.sail = make_foil(p.sail.foil);
  m.rudder = make_foil(p.rudder.foil);
  m.keel = make_foil(p.keel.foil);
  m.boom_pivot = p.sail.boom_pivot_m;
  m.sail_ce_along = p.sail.ce_along_boom_m;
  m.sail_ce_above = p.sail.ce_above_boom_m;
  m.rudder_cp = p.rudder.cp_m;
  m.keel_cp = p.keel.cp_m;
  const double half_rho_c = 0.5 * p.sail.foil.fluid_density_kgm3 * p.windage.drag_coefficient;
  m.windage_x = half_rho_c * p.windage.frontal_area_m2;
  m.windage_y = half_rho_c * p.windage.lateral_area_m2;
  m.windage_point = p.windage.centre_m;

  m.boom_inertia = p.boom.inertia_kgm2;
  m.boom_damping = p.boom.damping_nms;
  m.boom_mass = p.boom.mass_kg;
  m.boom_cg_along = p.boom.cg_along_boom_m;
  m.boom_max_rad = deg2rad(p.boom.max_angle_deg);
  m.sheet_rate_radps = deg2rad(p.boom.sheet_rate_dps);
  m.rudder_max_rad = deg2rad(p.rudder.max_angle_deg);
  m.rudder_rate_radps = deg2rad(p.rudder.rate_dps);
  m.propeller_pos = p.propeller.position_m;
  m.propeller_max_level = p.propeller.max_level;
  for (std::size_t i = 0; i < n_thrust; ++i) m.propeller_thrust[i] = p.propeller.thrust_n[i];
  return m;
}

}  // namespace brisa
