#include "sim/weather/weather.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "core/units.h"
#include "sim/weather/sea_from_wind.h"
#include "support/series_stats.h"

namespace brisa {
namespace {

WeatherSpec gusty(double speed, double from_deg) {
  WeatherSpec s;
  s.wind.model = WindModel::gusty;
  s.wind.speed_mps = speed;
  s.wind.from_rad = deg2rad(from_deg);
  return s;
}

double speed_of(const World& w) { return w.wind.velocity_ref_n.norm(); }
double from_of(const World& w) {
  const Vec3& v = w.wind.velocity_ref_n;
  return std::atan2(-v.y(), -v.x());
}

// An anchored boat (fixed position) in gusty wind, stepped at dt 0.01 s, the
// wind read every 0.1 s over a long run.
struct Record {
  std::vector<double> speed, shift;
};
Record anchored(const WeatherSpec& spec, std::uint64_t seed, double duration_s, Vec2 at = Vec2::Zero()) {
  Weather w(spec, seed);
  World world;
  w.start(0.0, at, world);
  Record r;
  const int n = static_cast<int>(duration_s / 0.01);
  for (int k = 0; k < n; ++k) {
    const double t = 0.01 * k;
    w.advance(t, at, world);
    if (k % 10 == 0) {
      r.speed.push_back(speed_of(world));
      r.shift.push_back(wrap_pi(from_of(world) - spec.wind.from_rad));
    }
  }
  return r;
}

TEST(Weather, GustSpeedStdAndAutocorrelationTimeWithinTenPercent) {
  WeatherSpec s = gusty(6.0, 270.0);
  s.wind.gusts.gust_intensity = 0.15;
  s.wind.gusts.gust_time_constant_s = 8.0;
  const Record r = anchored(s, 11, 40000.0);
  const double sd = stddev(r.speed), tau = autocorrelation_time(r.speed, 0.1, 40.0);
  std::printf("gust speed: mean %.3f m/s, std %.4f m/s (configured %.4f), 1/e time %.2f s (configured 8)\n",
              mean(r.speed), sd, 0.15 * 6.0, tau);
  EXPECT_NEAR(mean(r.speed), 6.0, 0.1);
  EXPECT_NEAR(sd, 0.9, 0.09);
  EXPECT_NEAR(tau, 8.0, 0.8);
}

TEST(Weather, DirectionShiftStdWithinTenPercent) {
  WeatherSpec s = gusty(6.0, 10.0);  // near north: shifts wrap across 0
  s.wind.gusts.gust_intensity = 0.0;
  s.wind.gusts.shift_std_rad = deg2rad(10.0);
  s.wind.gusts.shift_time_constant_s = 120.0;
  const Record r = anchored(s, 5, 200000.0);
  const double sd = rad2deg(stddev(r.shift)), tau = autocorrelation_time(r.shift, 0.1, 600.0);
  std::printf("direction shift: std %.3f deg (configured 10), 1/e time %.1f s (configured 120)\n", sd, tau);
  EXPECT_NEAR(sd, 10.0, 1.0);
  EXPECT_NEAR(tau, 120.0, 12.0);
  EXPECT_NEAR(stddev(r.speed), 0.0, 1e-9);  // no gusts on speed
}

TEST(Weather, GustCellsGiveBoatsAHundredMetresApartDifferentWind) {
  WeatherSpec s = gusty(5.0, 270.0);
  s.wind.gusts.gust_cell_m = 100.0;
  s.wind.gusts.shift_std_rad = 0.0;
  const Record a = anchored(s, 3, 20000.0), b = anchored(s, 3, 20000.0, Vec2(100.0, 0.0));
  const double r = correlation(a.speed, b.speed);
  std::printf("gust cells 100 m: speed correlation of two anchored boats 100 m apart (crosswind): %.3f\n", r);
  EXPECT_LT(r, 0.7);
  EXPECT_NEAR(stddev(a.speed), 0.75, 0.1);
}

TEST(Weather, SameSeedSameWindDifferentSeedDifferentWind) {
  const WeatherSpec s = gusty(5.0, 90.0);
  const Record a = anchored(s, 9, 100.0), b = anchored(s, 9, 100.0), c = anchored(s, 10, 100.0);
  EXPECT_EQ(a.speed, b.speed);
  EXPECT_NE(a.speed, c.speed);
}

TEST(Weather, WindIsContinuousBetweenTicks) {
  Weather w(gusty(6.0, 0.0), 1);
  World world;
  w.start(0.0, Vec2::Zero(), world);
  double prev = speed_of(world), max_jump = 0.0;
  for (int k = 1; k < 100000; ++k) {
    w.advance(0.01 * k, Vec2::Zero(), world);
    max_jump = std::max(max_jump, std::abs(speed_of(world) - prev));
    prev = speed_of(world);
  }
  EXPECT_LT(max_jump, 0.05);  // m/s per 0.01 s step; linear between 0.1 s samples
}

// Ticks come at the step that starts at their time over a long run, with the
// step times summed as a simulator sums them (the tick times were sums too:
// from about 5 100 s the tick came a step late).
TEST(Weather, TicksStayOnTheStepGridInLongRuns) {
  Weather w(gusty(6.0, 0.0), 1);
  World world;
  w.start(0.0, Vec2::Zero(), world);
  double t = 0.0, prev = w.now().speed_mps;
  int off_grid = 0;
  for (std::int64_t k = 1; k <= 2000000; ++k) {  // 20 000 s
    t += 0.01;
    w.advance(t, Vec2::Zero(), world);
    const bool ticked = w.now().speed_mps != prev;  // the gusts move it at every tick
    off_grid += ticked != (k % 10 == 0);
    prev = w.now().speed_mps;
  }
  EXPECT_EQ(off_grid, 0);
}

// The rate the physics step expands the wind with is the slope of the wind
// between ticks: wind(t + h) = wind(t) + rate h inside a tick interval.
TEST(Weather, WindRateIsTheSlopeBetweenTicks) {
  Weather w(gusty(6.0, 0.0), 1);
  World world;
  w.start(0.0, Vec2::Zero(), world);
  double largest = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double t = 0.1 * k + 0.02;  // inside the tick interval [0.1 k, 0.1 (k + 1))
    w.advance(t, Vec2::Zero(), world);
    const Vec3 v = world.wind.velocity_ref_n, rate = world.wind.rate_n;
    w.advance(t + 0.05, Vec2::Zero(), world);
    EXPECT_LT((world.wind.velocity_ref_n - (v + 0.05 * rate)).norm(), 1e-12) << "t " << t;
    largest = std::max(largest, rate.norm());
  }
  EXPECT_GT(largest, 0.1);  // the gusts move the wind [m/s^2]
}

TEST(Weather, ConstantWindIsInactiveAndSetsTheWorld) {
  WeatherSpec s;
  s.wind.speed_mps = 4.0;
  s.wind.from_rad = deg2rad(270.0);
  s.current.speed_mps = 0.3;
  s.current.to_rad = deg2rad(90.0);
  Weather w(s, 0);
  EXPECT_FALSE(w.active());
  World world;
  w.start(0.0, Vec2::Zero(), world);
  WindField expect;
  expect.set_from(4.0, deg2rad(270.0));
  EXPECT_EQ(world.wind.velocity_ref_n, expect.velocity_ref_n);  // the same bits as a constant world
  EXPECT_EQ(world.wind.rate_n, Vec3::Zero());
  EXPECT_NEAR(world.current.velocity_n.y(), 0.3, 1e-15);
  w.set_wind(8.0, deg2rad(0.0), 5.0, Vec2::Zero(), world);
  EXPECT_NEAR(world.wind.velocity_ref_n.x(), -8.0, 1e-12);  // from the north: the air goes south
}

TEST(Weather, TidalCurrentFollowsItsCosine) {
  WeatherSpec s;
  s.current.speed_mps = 0.1;
  s.current.to_rad = deg2rad(90.0);
  s.current.tidal_amplitude_mps = 0.5;
  s.current.tidal_period_s = 1000.0;
  s.current.tidal_to_rad = 0.0;  // floods north
  Weather w(s, 0);
  EXPECT_TRUE(w.active());
  World world;
  w.start(0.0, Vec2::Zero(), world);
  EXPECT_NEAR(world.current.velocity_n.x(), 0.5, 1e-12);
  EXPECT_NEAR(world.current.velocity_n.y(), 0.1, 1e-12);
  for (int k = 0; k <= 50000; ++k) w.advance(0.01 * k, Vec2::Zero(), world);  // t = 500 s: ebb
  EXPECT_NEAR(world.current.velocity_n.x(), -0.5, 1e-3);
  for (int k = 50001; k <= 75000; ++k) w.advance(0.01 * k, Vec2::Zero(), world);  // 750 s: slack
  EXPECT_NEAR(world.current.velocity_n.x(), 0.0, 1e-3);
}

TEST(Weather, SeaFromWindStartsDevelopedAndFollowsTheMeanWindWithItsLag) {
  WeatherSpec s = gusty(5.0, 200.0);
  s.sea.from_wind = true;
  s.sea.fetch_m = 10000.0;
  s.sea.response_time_s = 300.0;
  s.sea.shape.seed = 4;
  Weather w(s, 2);
  World world;  // shear 0.11 at 10 m: U10 = the reference speed
  w.start(0.0, Vec2::Zero(), world);
  const SeaState a = sea_from_wind(5.0, 10000.0), b = sea_from_wind(10.0, 10000.0);
  EXPECT_NEAR(significant_height(world.waves), a.significant_height_m, 1e-9);
  EXPECT_NEAR(w.now().sea_tp_s, a.peak_period_s, 1e-9);
  w.set_wind(10.0, deg2rad(200.0), 0.0, Vec2::Zero(), world);
  for (int k = 0; k <= 30000; ++k) w.advance(0.01 * k, Vec2::Zero(), world);  // one response time
  const double expect = b.significant_height_m + (a.significant_height_m - b.significant_height_m) * std::exp(-1.0);
  std::printf("sea: H_s %.3f -> %.3f m; after one response time %.3f m (expected %.3f), field %.3f m\n",
              a.significant_height_m, b.significant_height_m, w.now().sea_hs_m, expect,
              significant_height(world.waves));
  EXPECT_NEAR(w.now().sea_hs_m, expect, 0.01 * expect);
  EXPECT_NEAR(significant_height(world.waves), w.now().sea_hs_m, 0.025 * expect);  // rebuilt within 2 %
  EXPECT_NEAR(wrap_pi(world.waves.n > 0 ? w.now().sea_from_rad - deg2rad(200.0) : 1.0), 0.0, 1e-9);
}

// A sea that leaves full development (the wind rises at a fixed fetch) takes
// the JONSWAP shape at once, though H_s and T_p move by less than the 2 %
// that rebuilds the field (2.05 -> 2.07 m/s over 10 km crosses X = 2.3077e4).
TEST(Weather, ASeaLeavingFullDevelopmentChangesItsSpectrum) {
  WeatherSpec s = gusty(2.05, 0.0);
  s.wind.gusts.gust_intensity = 0.0;
  s.wind.gusts.shift_std_rad = 0.0;  // U10 = the mean speed (the reference height is 10 m)
  s.sea.from_wind = true;
  s.sea.fetch_m = 10000.0;
  s.sea.response_time_s = 1.0;
  Weather w(s, 2);
  World world;
  w.start(0.0, Vec2::Zero(), world);
  ASSERT_TRUE(sea_from_wind(2.05, 10000.0).fully_developed);
  ASSERT_FALSE(sea_from_wind(2.07, 10000.0).fully_developed);
  w.set_wind(2.07, 0.0, 0.0, Vec2::Zero(), world);
  for (int k = 0; k <= 2000; ++k) w.advance(0.01 * k, Vec2::Zero(), world);  // 20 response times
  WaveSpectrumParams p = s.sea.shape;
  p.significant_height_m = w.now().sea_hs_m;
  p.peak_period_s = w.now().sea_tp_s;
  p.spectrum = WaveSpectrum::jonswap;
  const WaveField jonswap = make_wave_field(p, 9.81);
  p.spectrum = WaveSpectrum::pierson_moskowitz;
  const WaveField pm = make_wave_field(p, 9.81);
  ASSERT_GT(world.waves.n, 0);
  double to_jonswap = 0.0, to_pm = 0.0;
  for (int i = 0; i < world.waves.n; ++i) {
    to_jonswap += std::abs(world.waves.omega[i] - jonswap.omega[i]);
    to_pm += std::abs(world.waves.omega[i] - pm.omega[i]);
  }
  EXPECT_LT(to_jonswap, 0.2 * to_pm) << "the field kept the Pierson-Moskowitz frequencies";
}

TEST(Weather, RecordDrivenWindReplaysTheRecordAndRejectsMeanChanges) {
  auto series = std::make_shared<WindSeries>();
  series->records = {{0.0, deg2rad(180.0), 4.0, -1.0}, {100.0, deg2rad(200.0), 6.0, -1.0}};
  WeatherSpec s;
  s.wind.model = WindModel::timeseries;
  s.wind.series = series;
  s.wind.gusts.gust_intensity = 0.0;
  s.wind.gusts.shift_std_rad = 0.0;
  Weather w(s, 0);
  World world;
  w.start(0.0, Vec2::Zero(), world);
  for (int k = 0; k <= 5000; ++k) w.advance(0.01 * k, Vec2::Zero(), world);
  EXPECT_NEAR(speed_of(world), 5.0, 1e-9);
  EXPECT_NEAR(rad2deg(wrap_2pi(from_of(world))), 190.0, 1e-6);
  EXPECT_THROW(w.set_wind(3.0, 0.0, 50.0, Vec2::Zero(), world), std::invalid_argument);
}

TEST(Weather, RecordGustsSetTheGustSigma) {
  // 5 m/s gusting 8 on every row: sigma_u = (8 - 5) / 3 = 1 m/s (peak factor 3).
  auto series = std::make_shared<WindSeries>();
  series->records = {{0.0, 0.0, 5.0, 8.0}, {600.0, 0.0, 5.0, 8.0}};
  series->loop = true;
  series->period_s = 1200.0;
  WeatherSpec s;
  s.wind.model = WindModel::timeseries;
  s.wind.series = series;
  s.wind.gusts.gust_intensity = 0.0;
  s.wind.gusts.shift_std_rad = 0.0;
  const Record r = anchored(s, 4, 30000.0);
  std::printf("record gusts: speed std %.4f m/s (expected 1)\n", stddev(r.speed));
  EXPECT_NEAR(stddev(r.speed), 1.0, 0.1);
  s.wind.gusts.gust_intensity = 0.4;  // a floor above the record's: 0.4 x 5 = 2 m/s
  EXPECT_NEAR(stddev(anchored(s, 4, 30000.0).speed), 2.0, 0.2);
}

TEST(Weather, AnIsolatedGustRowRampsTheGustsUpAndDown) {
  auto series = std::make_shared<WindSeries>();
  series->records = {{0.0, 0.0, 5.0, -1.0}, {100.0, 0.0, 5.0, 11.0}, {200.0, 0.0, 5.0, -1.0}};
  EXPECT_NEAR(series->at(100.0).gust_excess_mps, 6.0, 1e-12);
  EXPECT_NEAR(series->at(50.0).gust_excess_mps, 3.0, 1e-12);
  EXPECT_EQ(series->at(50.0).gust_mps, -1.0);  // the reported gust itself needs both neighbours
  EXPECT_EQ(series->at(0.0).gust_excess_mps, 0.0);
}

TEST(Weather, AJumpInTimeAdvancesTheSeaByTheTimeElapsed) {
  WeatherSpec s = gusty(5.0, 0.0);
  s.sea.from_wind = true;
  s.sea.response_time_s = 300.0;
  s.sea.shape.seed = 1;
  Weather w(s, 0);
  World world;
  w.start(0.0, Vec2::Zero(), world);
  w.set_wind(10.0, 0.0, 0.0, Vec2::Zero(), world);
  w.advance(3000.0, Vec2::Zero(), world);  // ten response times in one call
  EXPECT_NEAR(w.now().sea_hs_m, sea_from_wind(10.0, 0.0).significant_height_m, 1e-3);
}

TEST(Weather, ASeaRisingFromCalmKeepsAPhysicalSteepness) {
  // The sea is the sea state of a lagged wind, so H_s and T_p grow together
  // (relaxing them separately would give H/L ~ 1 in the first seconds).
  WeatherSpec s;
  s.sea.from_wind = true;
  s.sea.response_time_s = 300.0;
  s.sea.shape.seed = 2;
  Weather w(s, 0);
  World world;
  w.start(0.0, Vec2::Zero(), world);
  EXPECT_EQ(world.waves.n, 0);  // calm
  w.set_wind(kn2mps(20.0), 0.0, 0.0, Vec2::Zero(), world);
  const SeaState developed = sea_from_wind(kn2mps(20.0), 0.0);
  const double limit = developed.significant_height_m / (9.81 * developed.peak_period_s * developed.peak_period_s / kTwoPi);
  double worst = 0.0;
  for (int k = 0; k <= 300000; ++k) {  // 3000 s
    w.advance(0.01 * k, Vec2::Zero(), world);
    const WeatherNow n = w.now();
    if (n.sea_tp_s > 0.0) worst = std::max(worst, n.sea_hs_m / (9.81 * n.sea_tp_s * n.sea_tp_s / kTwoPi));
  }
  std::printf("sea from calm: max H_s / L_p %.4f (fully developed %.4f)\n", worst, limit);
  EXPECT_LE(worst, limit * (1.0 + 1e-9));
  EXPECT_NEAR(w.now().sea_hs_m, developed.significant_height_m, 0.01 * developed.significant_height_m);
}

TEST(Weather, StartRestoresTheConstructedSpec) {
  WeatherSpec s = gusty(5.0, 90.0);
  Weather w(s, 1);
  World world;
  w.start(0.0, Vec2::Zero(), world);
  const Vec3 first = world.wind.velocity_ref_n;
  w.set_wind(12.0, 0.0, 1.0, Vec2::Zero(), world);
  w.set_current(0.5, 0.0, 1.0, world);
  EXPECT_EQ(w.spec().wind.speed_mps, 12.0);
  w.start(0.0, Vec2::Zero(), world);
  EXPECT_EQ(w.spec().wind.speed_mps, 5.0);
  EXPECT_EQ(world.wind.velocity_ref_n, first);
  EXPECT_EQ(world.current.velocity_n.norm(), 0.0);
}

TEST(Weather, AnInactiveWeatherLeavesTheWorldAlone) {
  Weather w;
  World world;
  world.wind.set_from(6.0, 1.0);
  const Vec3 v = world.wind.velocity_ref_n;
  w.advance(5.0, Vec2::Zero(), world);
  EXPECT_EQ(world.wind.velocity_ref_n, v);
}

TEST(Weather, TimeGoingBackwardsStartsOverThere) {
  Weather w(gusty(6.0, 0.0), 3);
  World world;
  w.start(100.0, Vec2::Zero(), world);
  for (int k = 0; k < 100; ++k) w.advance(100.0 + 0.01 * k, Vec2::Zero(), world);
  w.advance(50.0, Vec2::Zero(), world);
  Weather fresh(gusty(6.0, 0.0), 3);
  World other;
  fresh.start(50.0, Vec2::Zero(), other);
  EXPECT_EQ(world.wind.velocity_ref_n, other.wind.velocity_ref_n);
}

TEST(Weather, RunTimeValuesFollowTheFilesRulesAndNameTheKey) {
  GustParams g;
  g.gust_intensity = 5.0;
  try {
    check_gust_params(g);
    ADD_FAILURE() << "gust_intensity 5 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "weather: gust_intensity = 5: must be in [0, 1]");
  }
  g = GustParams{};
  g.shift_std_rad = deg2rad(200.0);
  EXPECT_THROW(check_gust_params(g), std::invalid_argument);
  EXPECT_THROW(check_wind(NAN, 0.0), std::invalid_argument);
  EXPECT_THROW(check_current(0.1, INFINITY), std::invalid_argument);
  EXPECT_NO_THROW(check_gust_params(GustParams{}));
  // scales so small that the fields' phases leave fast_cos's range (the wind went NaN, or 0)
  const auto rule_of = [](GustParams p) {
    try {
      check_gust_params(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  g = GustParams{};
  g.gust_time_constant_s = 1e-300;
  EXPECT_EQ(rule_of(g), "weather: gust_time_constant_s = 1e-300: must be in [0.1, 1e7] s");
  g = GustParams{};
  g.gust_cell_m = 1e-300;
  EXPECT_EQ(rule_of(g), "weather: gust_cell_m = 1e-300: must be 0 (the same gust everywhere) or in [1, 1e7] m");
  g.gust_cell_m = 1.0;
  EXPECT_EQ(rule_of(g), "accepted");
  g = GustParams{};
  g.shift_time_constant_s = 0.5;
  EXPECT_EQ(rule_of(g), "weather: shift_time_constant_s = 0.5: must be in [1, 1e7] s");
}

TEST(Weather, TheSmallestGustScalesGiveAFiniteWindOverAMillionSeconds) {
  WeatherSpec s = gusty(10.0, 0.0);
  s.wind.gusts.gust_time_constant_s = kMinGustTimeConstant_s;
  s.wind.gusts.gust_cell_m = kMinGustCell_m;
  s.wind.gusts.shift_time_constant_s = kMinShiftTimeConstant_s;
  Weather w(s, 3);
  World world;
  w.start(0.0, Vec2(3000.0, -2000.0), world);
  double lo = 1e9, hi = -1e9;
  for (double t = 0.0; t < 1e6; t += 997.0) {
    w.advance(t, Vec2(3000.0, -2000.0), world);
    const double v = world.wind.velocity_ref_n.norm();
    ASSERT_TRUE(std::isfinite(v)) << t;
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  EXPECT_LT(lo, 9.0);  // still gusting, around the mean
  EXPECT_GT(hi, 11.0);
}

TEST(Weather, InvalidSpecsThrow) {
  WeatherSpec s = gusty(5.0, 0.0);
  s.wind.gusts.gust_time_constant_s = 0.0;
  EXPECT_THROW(Weather(s, 0), std::invalid_argument);
  WeatherSpec r;
  r.wind.model = WindModel::timeseries;  // no record
  EXPECT_THROW(Weather(r, 0), std::invalid_argument);
  WeatherSpec c;
  c.current.tidal_period_s = -1.0;
  EXPECT_THROW(Weather(c, 0), std::invalid_argument);
}

}  // namespace
}  // namespace brisa
