// Weather: the time-varying wind, sea and current of one world
// (docs/weather.md). Samples the wind model every kTickS at the boat and
// interpolates linearly in between; lags a wind-coupled sea behind the mean
// wind (the sea state of a lagged wind) and retunes the wave field when it has moved;
// evaluates tidal currents. Deterministic from its seed; runtime changes
// ("atmospheric control", paper §4.2.3) go through set_wind / set_current.
#pragma once

#include <cstdint>
#include <memory>

#include "core/types.h"
#include "core/units.h"
#include "sim/fields/waves.h"
#include "sim/weather/gust_field.h"
#include "sim/weather/wind_series.h"
#include "sim/world.h"

namespace brisa {

enum class WindModel { constant, gusty, timeseries, guanabara };

/// Gusts on speed and shifts of direction (scenario wind.model gusty; also
/// layered on a timeseries or the guanabara preset).
struct GustParams {
  double gust_intensity = 0.15;         ///< std of speed / mean speed [-]
  double gust_time_constant_s = 8.0;    ///< gust autocorrelation time [s]
  double gust_cell_m = 0.0;             ///< gust cell size drifting with the wind [m]; 0 = uniform
  double shift_std_rad = deg2rad(10.0);  ///< std of the direction shift [rad]
  double shift_time_constant_s = 120.0;
};

struct WindSpec {
  WindModel model = WindModel::constant;
  double speed_mps = 0.0;  ///< constant, gusty: mean speed at the reference height
  double from_rad = 0.0;   ///< constant, gusty: mean compass from-direction
  GustParams gusts;        ///< gusty; timeseries, guanabara: intensity is a floor under the record's gusts
  std::shared_ptr<const WindSeries> series;  ///< timeseries, guanabara
  double series_offset_s = 0.0;              ///< record time at t = 0 (guanabara: start hour)
};

/// Waves from the wind (scenario waves.from_wind).
struct SeaSpec {
  bool from_wind = false;
  double fetch_m = 0.0;             ///< <= 0: fully developed
  double response_time_s = 600.0;   ///< first-order lag of the sea behind the mean wind
  WaveSpectrumParams shape;         ///< components, spread, gamma, steepness, seed (H_s, T_p, from set here)
};

/// Uniform current plus an optional tide along an axis:
/// v(t) = v_mean + A cos(2 pi t / T + phase) [cos to_tide, sin to_tide].
struct CurrentSpec {
  double speed_mps = 0.0;
  double to_rad = 0.0;
  double tidal_amplitude_mps = 0.0;
  double tidal_period_s = 44714.16;  ///< M2 lunar semidiurnal, 12.4206 h (Pugh 1987)
  double tidal_phase_rad = 0.0;
  double tidal_to_rad = 0.0;         ///< flood direction (the current goes TO it at phase 0)
};

/// Bounds of the gust and shift fields' scales: their fastest modes (40.7 /
/// tau rad/s, 20.3 / L rad/m: gust_field.cc's quantiles) then stay inside
/// fast_cos's range (7e15 rad) over a 1e9 s scenario, the cells drifting
/// 1e11 m at 100 m/s; a gust cell of 0 is no cell.
inline constexpr double kMinGustTimeConstant_s = 0.1, kMinShiftTimeConstant_s = 1.0;
inline constexpr double kMaxGustTimeConstant_s = 1e7, kMinGustCell_m = 1.0, kMaxGustCell_m = 1e7;
inline bool gust_cell_allowed(double cell_m) {
  return cell_m == 0.0 || (cell_m >= kMinGustCell_m && cell_m <= kMaxGustCell_m);
}
inline constexpr const char* kGustCellRule = "must be 0 (the same gust everywhere) or in [1, 1e7] m";

/// The rules of the scenario and task files, for values given at run time:
/// throw std::invalid_argument("weather: key = value: rule").
void check_gust_params(const GustParams& g);
void check_wind(double speed_mps, double from_rad);
void check_current(double speed_mps, double to_rad);

struct WeatherSpec {
  WindSpec wind;
  SeaSpec sea;
  CurrentSpec current;
};

/// What the weather does now (for logging and the APIs).
struct WeatherNow {
  double mean_speed_mps = 0.0, mean_from_rad = 0.0;  ///< before gusts and shifts
  double speed_mps = 0.0, from_rad = 0.0;            ///< at the boat, at the last tick
  double sea_hs_m = 0.0, sea_tp_s = 0.0, sea_from_rad = 0.0;  ///< wind-coupled sea (0 when off)
};

class Weather {
 public:
  static constexpr double kTickS = 0.1;  ///< wind sample period [s]
  /// A step starting this close before a tick takes it [s]: the summed step
  /// time drifts from k dt by 1e-9 s after about 1 300 s at dt 0.01, by 1e-6 s after 24 500 s.
  static constexpr double kTickSlackS = 1e-6;

  Weather() = default;  ///< constant calm, inactive
  /// Throws std::invalid_argument on invalid parameters.
  Weather(const WeatherSpec& spec, std::uint64_t seed, double gravity_mps2 = 9.81);

  /// True when the world changes by itself (gusts, a record, a tide, a sea that follows the wind).
  bool active() const { return active_; }

  /// Sets the world at time t for a boat at (north, east): call at reset.
  void start(double t_s, const Vec2& boat_ne, World& w);
  /// Updates the world before the physics step at time t (cheap between ticks).
  void advance(double t_s, const Vec2& boat_ne, World& w) {
    if (!active_) return;  // the world holds what start() / set_*() wrote
    // a tick at the step that starts at its time, whatever the rounding of the sum of steps
    if (t_s >= tick_t_[1] - kTickSlackS || t_s < tick_t_[0] - kTickSlackS) tick(t_s, boat_ne, w);
    write_wind((t_s - tick_t_[0]) * (1.0 / kTickS), w);
  }

  /// Runtime changes: mean wind (constant and gusty models) and current.
  /// Throws std::invalid_argument ("weather: key = value: rule") for a bad
  /// value, or for a record-driven wind model. They hold until start()
  /// (Simulator::reset), which restores the constructed spec.
  void set_wind(double speed_mps, double from_rad, double t_s, const Vec2& boat_ne, World& w);
  void set_current(double speed_mps, double to_rad, double t_s, World& w);
  /// New gust parameters (any model but constant).
  void set_gusts(const GustParams& g, double t_s, const Vec2& boat_ne, World& w);

  const WeatherSpec& spec() const { return spec_; }
  WeatherNow now() const { return now_; }

 private:
  struct Sample {
    double mean_speed = 0.0, mean_from = 0.0, speed = 0.0, from = 0.0;
  };
  Sample sample(double t_s, const Vec2& boat_ne) const;
  void tick(double t_s, const Vec2& boat_ne, World& w);
  /// The wind a fraction s of the way from the last tick to the next, and its
  /// rate (linear in between: the physics step expands it over the step).
  void write_wind(double s, World& w) const {
    w.wind.velocity_ref_n = wind_[0] + s * (wind_[1] - wind_[0]);
    w.wind.rate_n = (wind_[1] - wind_[0]) * (1.0 / kTickS);
  }
  void set_now(const Sample& a);
  void refill(double t_s, const Vec2& boat_ne);
  void update_sea(double dt_s, const Vec2& boat_ne, double t_s, World& w, bool force);
  void update_current(double t_s, World& w) const;
  void build_fields();

  WeatherSpec initial_;      ///< as constructed (start() restores it)
  WeatherSpec spec_;         ///< with the run-time changes
  bool changed_ = false;
  std::uint64_t seed_ = 0;
  double gravity_ = 9.81;
  bool active_ = false;
  GustField gust_, shift_;
  double tick_t_[2] = {0.0, -1.0};  ///< times of the two samples in use (tick_t_[1] < 0: none)
  double tick_origin_s_ = 0.0;      ///< tick n is at tick_origin_s_ + n kTickS
  std::int64_t ticks_ = 0;          ///< ticks since the origin (tick_t_[0] is tick ticks_)
  Vec3 wind_[2] = {Vec3::Zero(), Vec3::Zero()};
  Sample next_;                     ///< the sample at tick_t_[1]
  Vec2 drift_ = Vec2::Zero();       ///< integral of the mean wind (gust cells drift with it) [m]
  double sea_u10_ = 0.0, sea_from_ = 0.0;  ///< the lagged effective wind of the sea
  double built_hs_ = -1.0, built_tp_ = 0.0, built_from_ = 0.0;  ///< the wave field's
  bool built_developed_ = false;  ///< ... and its spectrum (Pierson-Moskowitz when fully developed)
  WeatherNow now_;
};

}  // namespace brisa
