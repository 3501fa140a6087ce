// Table 1: the upwind VMG sweep behind beat_angle_rad.
#include <cstdio>

#include "core/units.h"

#include "common.h"

namespace brisa::pid_experiments {

namespace {

double vmg(Episode& e, const SailingPid& hold, double wind_mps, double twa_deg, double sheet_deg) {
  return held_course(e, hold, wind_mps, twa_deg, sheet_deg).surge * std::cos(deg2rad(twa_deg));
}

}  // namespace

// Returns false if a wind's best beat angle is outside 45-65 deg.
bool vmg_sweep(bool quick) {
  const std::vector<double> winds = quick ? std::vector<double>{2, 4, 6} : std::vector<double>{2, 3, 4, 5, 6};
  const std::vector<double> twas = quick ? range(40, 70, 5) : range(36, 80, 2);
  const std::vector<double> sheets = quick ? range(5, 45, 10) : range(0, 60, 5);
  Episode e;
  const SailingPid hold = task_pid(e.layout, e.env->task(), course_holder());
  std::printf("1. Upwind VMG u cos(TWA) [m/s], %s, wind from 0, course held 120 s, mean surge of the last 40 s,\n"
              "   best of sheets %g-%g deg (step %g)\n   TWA",
              kTask, sheets.front(), sheets.back(), sheets[1] - sheets[0]);
  for (double w : winds) std::printf("  %g m/s", w);
  std::printf("\n");
  std::vector<std::vector<double>> best(winds.size(), std::vector<double>(twas.size(), kNaN));
  for (std::size_t j = 0; j < twas.size(); ++j) {
    std::printf("   %3.0f", twas[j]);
    for (std::size_t i = 0; i < winds.size(); ++i) {
      for (double sh : sheets) {
        const double v = vmg(e, hold, winds[i], twas[j], sh);
        if (std::isfinite(v) && !(v <= best[i][j])) best[i][j] = v;
      }
      std::printf("  %7.3f", best[i][j]);
    }
    std::printf("\n");
  }
  std::printf("   wind  best TWA  best VMG  TWA within 2 %% of best  within 5 %%\n");
  bool ok = true;
  for (std::size_t i = 0; i < winds.size(); ++i) {
    std::size_t b = 0;
    for (std::size_t j = 0; j < twas.size(); ++j)
      if (best[i][j] > best[i][b] || !std::isfinite(best[i][b])) b = j;
    double lo[2] = {twas[b], twas[b]}, hi[2] = {twas[b], twas[b]};
    for (std::size_t j = 0; j < twas.size(); ++j)
      for (int t = 0; t < 2; ++t)
        if (best[i][j] >= (t ? 0.95 : 0.98) * best[i][b]) lo[t] = std::min(lo[t], twas[j]), hi[t] = std::max(hi[t], twas[j]);
    std::printf("   %4g  %8.0f  %8.3f  %22.0f-%.0f  %7.0f-%.0f\n", winds[i], twas[b], best[i][b], lo[0], hi[0], lo[1], hi[1]);
    ok = ok && twas[b] >= 45.0 && twas[b] <= 65.0 && best[i][b] > 0.0;
  }
  return ok;
}

}  // namespace brisa::pid_experiments
