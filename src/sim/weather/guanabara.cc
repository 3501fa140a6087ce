// The guanabara preset. Published facts (Oliveira-Junior, Terassi & Gois
// 2017, Rev. Bras. Climatol. 21, doi 10.5380/abclima.v21i0.51492, METAR
// 2003-2013): SBRJ (Santos Dumont, nearer the ocean) has winds from S more
// than 32 % of the time and the stronger sea-breeze signal; SBGL (Galeao)
// has mostly SE and E. EVERYTHING in the tables below (hourly speeds and
// gusts, the night land breeze from N/NW, the hours of the transitions) is
// Brisa's synthetic assumption, shaped so that the interpolated direction
// reproduces those dominant sectors (tests/sim/weather/guanabara_test.cc).
#include "sim/weather/guanabara.h"

#include <cmath>

#include "core/units.h"

namespace brisa {

namespace {

struct Hour {
  double from_deg, speed_kn, gust_kn;
};
using Table = std::array<Hour, 24>;  // local solar hour 0..23

// SBRJ, synthetic: land breeze from N/NW at night (3-4 kn), light and
// backing through E in the morning, sea breeze from S 10-18 h peaking
// 11 kn (5.7 m/s) mid-afternoon, veering SE in the evening.
constexpr Table kSbrj{{
    {345, 4.0, 7},  {340, 4.0, 7},  {330, 4.0, 7},  {325, 3.5, 6},   // 00-03
    {330, 3.5, 6},  {340, 3.0, 6},  {355, 3.0, 6},  {30, 2.0, 5},    // 04-07
    {80, 2.5, 5},   {130, 4.0, 7},  {165, 6.0, 10}, {175, 8.0, 13},  // 08-11
    {180, 9.0, 14}, {185, 10.0, 15}, {185, 11.0, 17}, {180, 11.0, 17},  // 12-15
    {180, 10.5, 16}, {175, 10.0, 15}, {170, 8.0, 13}, {155, 7.0, 11},  // 16-19
    {145, 6.0, 10}, {140, 5.0, 8},  {125, 4.0, 7},  {60, 4.0, 7},    // 20-23
}};

// SBGL, synthetic: light N/NE at night (3 kn), E in the morning, SE sea
// breeze in the afternoon peaking 10 kn (5.1 m/s), back to E in the evening.
constexpr Table kSbgl{{
    {60, 4.0, 7},   {40, 3.0, 6},   {20, 3.0, 6},   {0, 3.0, 6},     // 00-03
    {350, 3.0, 6},  {355, 3.0, 6},  {10, 3.0, 6},   {40, 3.0, 6},    // 04-07
    {70, 4.0, 7},   {90, 5.0, 8},   {100, 6.0, 10}, {115, 7.0, 11},  // 08-11
    {130, 8.0, 13}, {140, 9.0, 14}, {145, 10.0, 15}, {145, 10.0, 16},  // 12-15
    {140, 10.0, 15}, {135, 9.0, 14}, {125, 8.0, 13}, {110, 7.0, 11},  // 16-19
    {100, 6.0, 10}, {90, 5.0, 8},   {85, 5.0, 8},   {75, 4.0, 7},    // 20-23
}};

}  // namespace

WindSeries guanabara_series(GuanabaraStation station) {
  const Table& table = station == GuanabaraStation::sbrj ? kSbrj : kSbgl;
  WindSeries s;
  s.source = "guanabara:" + station_name(station);
  for (int h = 0; h < 24; ++h) {
    const Hour& e = table[h];
    s.records.push_back({3600.0 * h, deg2rad(e.from_deg), kn2mps(e.speed_kn), kn2mps(e.gust_kn)});
  }
  s.loop = true;
  s.period_s = loop_period_s(s.records);  // 86400 s: 23 h blends into 0 h
  return s;
}

GuanabaraGusts guanabara_gusts(GuanabaraStation) {
  // Brisa's assumptions (not from the source), the same at both stations.
  GuanabaraGusts g;
  g.gust_intensity = 0.2;
  g.gust_time_constant_s = 8.0;
  g.shift_std_rad = deg2rad(15.0);
  g.shift_time_constant_s = 900.0;
  return g;
}

int sector_of(double from_rad) {
  const double deg = compass_deg(from_rad);  // [0, 360), NaN for a non-finite angle
  if (std::isnan(deg)) return 0;
  return static_cast<int>(std::floor((deg + 22.5) / 45.0)) % 8;  // N = [-22.5, 22.5)
}

std::string station_name(GuanabaraStation station) { return station == GuanabaraStation::sbrj ? "sbrj" : "sbgl"; }

}  // namespace brisa
