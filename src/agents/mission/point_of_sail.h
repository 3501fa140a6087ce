// Points of sail from the true wind angle off the bow (paper Fig. 29):
// in irons [0, 30), close-hauled [30, 60), close reach [60, 80), beam reach
// [80, 100), broad reach [100, 150), running [150, 180] deg (docs/mission.md).
#pragma once

#include <array>
#include <string_view>

namespace brisa::agents {

enum class PointOfSail { in_irons, close_hauled, close_reach, beam_reach, broad_reach, running };
inline constexpr int kPointsOfSail = 6;
inline constexpr std::array<std::string_view, kPointsOfSail> kPointOfSailNames = {
    "in_irons", "close_hauled", "close_reach", "beam_reach", "broad_reach", "running"};

/// twa_rad: true wind from-direction minus heading, any sign or wrap.
PointOfSail point_of_sail(double twa_rad);

}  // namespace brisa::agents
