#include "sim/weather/weather.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/rng.h"
#include "core/units.h"
#include "sim/weather/sea_from_wind.h"

namespace brisa {

namespace {

// derive_seed() streams of the weather's random fields.
constexpr std::uint64_t kGustStream = 1, kShiftStream = 2;

// Peak factor: a reported gust is about mean + 3 sigma of the speed over the
// observation (Davenport 1964 peak factor for ~10 min records).
constexpr double kGustPeakFactor = 3.0;

// A wind-coupled wave field is rebuilt when the relaxed sea has moved by this much.
constexpr double kSeaRelTolerance = 0.02;
constexpr double kSeaDirTolerance = 0.0349066;  // 2 deg
constexpr double kMinSeaHeight = 1e-3;  // below this H_s [m] the sea is calm (no components)

bool finite_nonneg(double x) { return std::isfinite(x) && x >= 0.0; }

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// "key = value: rule" when x breaks the rule (lo <= x <= hi, or lo < x with open_lo).
void require_range(const char* key, double x, double lo, double hi, bool open_lo, const char* rule) {
  const bool ok = std::isfinite(x) && (open_lo ? x > lo : x >= lo) && x <= hi;
  if (!ok) throw std::invalid_argument(std::string("weather: ") + key + " = " + number(x) + ": " + rule);
}

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

void check_gust_params(const GustParams& g) {
  require_range("gust_intensity", g.gust_intensity, 0.0, 1.0, false, "must be in [0, 1]");
  require_range("gust_time_constant_s", g.gust_time_constant_s, kMinGustTimeConstant_s, kMaxGustTimeConstant_s,
                false, "must be in [0.1, 1e7] s");
  if (!gust_cell_allowed(g.gust_cell_m))
    throw std::invalid_argument("weather: gust_cell_m = " + number(g.gust_cell_m) + ": " + kGustCellRule);
  require_range("shift_std_deg", rad2deg(g.shift_std_rad), 0.0, 90.0, false, "must be in [0, 90]");
  require_range("shift_time_constant_s", g.shift_time_constant_s, kMinShiftTimeConstant_s, kMaxGustTimeConstant_s,
                false, "must be in [1, 1e7] s");
}

void check_wind(double speed_mps, double from_rad) {
  require_range("wind_speed_mps", speed_mps, 0.0, kInf, false, "must be finite and >= 0");
  require_range("wind_from_deg", rad2deg(from_rad), -kInf, kInf, false, "must be finite");
}

void check_current(double speed_mps, double to_rad) {
  require_range("current_speed_mps", speed_mps, 0.0, kInf, false, "must be finite and >= 0");
  require_range("current_to_deg", rad2deg(to_rad), -kInf, kInf, false, "must be finite");
}

Weather::Weather(const WeatherSpec& spec, std::uint64_t seed, double gravity_mps2)
    : initial_(spec), spec_(spec), seed_(seed), gravity_(gravity_mps2) {
  const WindSpec& w = spec.wind;
  check_wind(w.speed_mps, w.from_rad);
  check_gust_params(w.gusts);
  const bool recorded = w.model == WindModel::timeseries || w.model == WindModel::guanabara;
  if (recorded && (!w.series || w.series->records.empty()))
    throw std::invalid_argument("weather: a timeseries / guanabara wind needs a wind record");
  const SeaSpec& s = spec.sea;
  if (s.from_wind && (!std::isfinite(s.fetch_m) || !(s.response_time_s > 0.0)))
    throw std::invalid_argument("weather: sea fetch must be finite, response time > 0");
  const CurrentSpec& c = spec.current;
  if (!finite_nonneg(c.speed_mps) || !finite_nonneg(c.tidal_amplitude_mps) || !(c.tidal_period_s > 0.0) ||
      !std::isfinite(c.to_rad) || !std::isfinite(c.tidal_phase_rad) || !std::isfinite(c.tidal_to_rad))
    throw std::invalid_argument("weather: current speeds must be >= 0, tidal period > 0, angles finite");
  build_fields();
}

void Weather::build_fields() {
  const WindSpec& w = spec_.wind;
  const bool gusty = w.model != WindModel::constant;
  gust_ = GustField();
  shift_ = GustField();
  if (gusty) {  // unit-std gusts (scaled by sigma_u at each sample), shifts in radians
    gust_ = GustField({1.0, w.gusts.gust_time_constant_s, w.gusts.gust_cell_m}, derive_seed(seed_, kGustStream));
    shift_ = GustField({w.gusts.shift_std_rad, w.gusts.shift_time_constant_s, 0.0}, derive_seed(seed_, kShiftStream));
  }
  active_ = gusty || spec_.sea.from_wind || spec_.current.tidal_amplitude_mps > 0.0;
}

// The wind at the boat at time t: the model's mean, the gust on speed
// (sigma_u = intensity x mean; for a record, at least its interpolated
// gust excess / peak factor) and the direction shift.
Weather::Sample Weather::sample(double t_s, const Vec2& boat_ne) const {
  const WindSpec& w = spec_.wind;
  Sample s;
  double sigma_u = 0.0;
  if (w.model == WindModel::constant || w.model == WindModel::gusty) {
    s.mean_speed = w.speed_mps;
    s.mean_from = w.from_rad;
    sigma_u = w.gusts.gust_intensity * s.mean_speed;
  } else {
    const WindAt r = w.series->at(t_s + w.series_offset_s);
    s.mean_speed = r.speed_mps;
    s.mean_from = r.from_rad;
    sigma_u = std::max(r.gust_excess_mps / kGustPeakFactor, w.gusts.gust_intensity * s.mean_speed);
  }
  s.speed = s.mean_speed;
  s.from = s.mean_from;
  if (w.model != WindModel::constant) {
    const Vec2 x = boat_ne - drift_;  // in the frame drifting with the mean wind
    const double u = s.mean_speed + sigma_u * gust_.value(t_s, x.x(), x.y());
    s.speed = u < 0.0 ? 0.0 : u;  // a NaN stays one (the step then flags the state)
    s.from = wrap_2pi(s.mean_from + shift_.value(t_s));
  }
  return s;
}

void Weather::start(double t_s, const Vec2& boat_ne, World& w) {
  if (changed_) {  // run-time changes hold until a restart
    spec_ = initial_;
    build_fields();
    changed_ = false;
  }
  drift_.setZero();
  built_hs_ = -1.0;
  refill(t_s, boat_ne);
  update_sea(0.0, boat_ne, t_s, w, true);
  update_current(t_s, w);
  write_wind(0.0, w);
}

// Both samples anew from time t (start, runtime changes).
void Weather::refill(double t_s, const Vec2& boat_ne) {
  const Sample a = sample(t_s, boat_ne), b = sample(t_s + kTickS, boat_ne);
  tick_origin_s_ = t_s;
  ticks_ = 0;
  tick_t_[0] = t_s;
  tick_t_[1] = t_s + kTickS;
  wind_[0] = WindField::velocity_from(a.speed, a.from);
  wind_[1] = WindField::velocity_from(b.speed, b.from);
  set_now(a);
  next_ = b;
}

void Weather::set_now(const Sample& a) {
  now_.mean_speed_mps = a.mean_speed, now_.mean_from_rad = a.mean_from;
  now_.speed_mps = a.speed, now_.from_rad = a.from;
}

void Weather::tick(double t_s, const Vec2& boat_ne, World& w) {
  if (!active_) return;
  double elapsed = kTickS;  // since the previous tick
  if (t_s >= tick_t_[1] + kTickS - kTickSlackS || t_s < tick_t_[0] - kTickSlackS) {  // a jump in time: start over there
    elapsed = std::max(0.0, t_s - tick_t_[0]);
    refill(t_s, boat_ne);
  } else {
    tick_t_[0] = tick_t_[1];
    wind_[0] = wind_[1];
    set_now(next_);
    tick_t_[1] = tick_origin_s_ + static_cast<double>(++ticks_ + 1) * kTickS;  // a product: no drift
    next_ = sample(tick_t_[1], boat_ne);
    wind_[1] = WindField::velocity_from(next_.speed, next_.from);
  }
  drift_ += elapsed * WindField::velocity_from(now_.mean_speed_mps, now_.mean_from_rad).head<2>();
  update_sea(elapsed, boat_ne, t_s, w, false);
  update_current(t_s, w);
}

// The sea is the sea state of an effective wind that follows the mean wind
// (at 10 m) with a first-order lag, so that H_s and T_p always obey the
// growth laws together (a physical steepness while the sea builds or decays);
// the wave field is rebuilt, phase-continuous at the boat, when it moved.
void Weather::update_sea(double dt_s, const Vec2& boat_ne, double t_s, World& w, bool force) {
  const SeaSpec& sp = spec_.sea;
  if (!sp.from_wind) return;
  const double u10 = now_.mean_speed_mps * w.wind.shear_factor(10.0);
  if (force) {
    sea_u10_ = u10, sea_from_ = now_.mean_from_rad;
  } else {
    const double a = 1.0 - std::exp(-dt_s / sp.response_time_s);
    sea_u10_ += a * (u10 - sea_u10_);
    sea_from_ = wrap_2pi(sea_from_ + a * wrap_pi(now_.mean_from_rad - sea_from_));
  }
  const SeaState target = sea_from_wind(sea_u10_, sp.fetch_m > 0.0 ? sp.fetch_m : 0.0, gravity_);
  const double hs = target.significant_height_m, tp = target.peak_period_s;
  now_.sea_hs_m = hs, now_.sea_tp_s = tp, now_.sea_from_rad = sea_from_;
  const bool moved = built_hs_ < 0.0 ||
                     std::abs(hs - built_hs_) > kSeaRelTolerance * std::max(built_hs_, 0.01) ||
                     std::abs(tp - built_tp_) > kSeaRelTolerance * std::max(built_tp_, 0.1) ||
                     std::abs(wrap_pi(sea_from_ - built_from_)) > kSeaDirTolerance ||
                     target.fully_developed != built_developed_;  // the spectrum's shape changes
  if (!moved) return;
  WaveSpectrumParams p = sp.shape;
  p.spectrum = target.fully_developed ? WaveSpectrum::pierson_moskowitz : WaveSpectrum::jonswap;
  p.significant_height_m = hs;
  p.peak_period_s = tp;
  p.from_deg = rad2deg(sea_from_);
  const WaveField fresh = hs >= kMinSeaHeight && tp > 0.0 ? make_wave_field(p, gravity_) : WaveField{};
  if (force) w.waves = fresh;
  else retune_waves(w.waves, fresh, boat_ne.x(), boat_ne.y(), t_s);
  built_hs_ = hs, built_tp_ = tp, built_from_ = sea_from_, built_developed_ = target.fully_developed;
}

void Weather::update_current(double t_s, World& w) const {
  const CurrentSpec& c = spec_.current;
  w.current.set_to(c.speed_mps, c.to_rad);
  if (c.tidal_amplitude_mps > 0.0) {
    CurrentField tide;
    tide.set_to(c.tidal_amplitude_mps * std::cos(kTwoPi * t_s / c.tidal_period_s + c.tidal_phase_rad), c.tidal_to_rad);
    w.current.velocity_n += tide.velocity_n;
  }
}

void Weather::set_wind(double speed_mps, double from_rad, double t_s, const Vec2& boat_ne, World& w) {
  WindSpec& ws = spec_.wind;
  if (ws.model == WindModel::timeseries || ws.model == WindModel::guanabara)
    throw std::invalid_argument("weather: the mean wind of a timeseries / guanabara model follows its record");
  check_wind(speed_mps, from_rad);
  changed_ = true;
  ws.speed_mps = speed_mps;
  ws.from_rad = from_rad;
  refill(t_s, boat_ne);
  write_wind(0.0, w);
}

void Weather::set_current(double speed_mps, double to_rad, double t_s, World& w) {
  check_current(speed_mps, to_rad);
  changed_ = true;
  spec_.current.speed_mps = speed_mps;
  spec_.current.to_rad = to_rad;
  update_current(t_s, w);
}

void Weather::set_gusts(const GustParams& g, double t_s, const Vec2& boat_ne, World& w) {
  check_gust_params(g);
  changed_ = true;
  if (spec_.wind.model == WindModel::constant) spec_.wind.model = WindModel::gusty;
  spec_.wind.gusts = g;
  build_fields();
  refill(t_s, boat_ne);
  write_wind(0.0, w);
}

}  // namespace brisa
