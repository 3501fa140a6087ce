// The guanabara wind preset (docs/weather.md): a diurnal sea-breeze cycle
// for Guanabara Bay, Rio de Janeiro, shaped on the dominant directions
// published for its airport stations (Oliveira-Junior et al. 2017,
// doi 10.5380/abclima.v21i0.51492: S > 32 % of the time at Santos Dumont
// SBRJ; SE and E at Galeao SBGL). The hourly table is Brisa's synthetic
// construction around those facts, labelled as such.
#pragma once

#include <array>
#include <string>

#include "sim/weather/wind_series.h"

namespace brisa {

enum class GuanabaraStation { sbrj, sbgl };

/// The preset's 24 h cycle as a looping series, t = 0 at local solar
/// midnight (the caller offsets it by the scenario's start_hour).
WindSeries guanabara_series(GuanabaraStation station);

/// The preset's gust and shift statistics (documented with the table).
struct GuanabaraGusts {
  double gust_intensity = 0.0;         ///< std of speed / mean speed [-]
  double gust_time_constant_s = 0.0;
  double shift_std_rad = 0.0;
  double shift_time_constant_s = 0.0;
};
GuanabaraGusts guanabara_gusts(GuanabaraStation station);

/// Eight 45-degree sectors centred on N, NE, E, SE, S, SW, W, NW.
inline constexpr std::array<const char*, 8> kSectorNames{"N", "NE", "E", "SE", "S", "SW", "W", "NW"};
/// The sector a wind from `from_rad` comes from (0 = N ... 7 = NW); 0 for a
/// non-finite angle.
int sector_of(double from_rad);

/// Station name for messages and files: "sbrj" / "sbgl".
std::string station_name(GuanabaraStation station);

}  // namespace brisa
