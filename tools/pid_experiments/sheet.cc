// Table 5: the sheet polar behind the sheet law |AWA| - 27 deg.
#include <algorithm>
#include <cstdio>

#include "core/units.h"

#include "common.h"

namespace brisa::pid_experiments {

namespace {

// ---- 5. Sheet polar: the course held 120 s at each TWA and fixed sheet (table 1's set-up), the
// best sheet by mean surge of the last 40 s, against the PID's law clamp(|AWA| - 27, 0, 65) and
// the original's |AWA| / 2 (|AWA|: the mean of the last 40 s at the best sheet).
PidParams original_sheet() {
  PidParams p = course_holder();
  p.sheet_gain = 0.5, p.sheet_offset_rad = 0.0, p.sheet_max_rad = deg2rad(90.0);
  return p;
}

}  // namespace

// Returns false if close-hauled (TWA 50 deg at 5 m/s) the best sheet is not nearer |AWA| - 27
// than |AWA| / 2, or the PID's law is not faster there than the original's.
bool sheet_polar(bool quick) {
  const std::vector<double> winds = quick ? std::vector<double>{5} : std::vector<double>{3, 5};
  const std::vector<double> twas = quick ? std::vector<double>{50, 90} : range(30, 180, 10);
  Episode e;
  const SailingPid hold = task_pid(e.layout, e.env->task(), course_holder());
  const SailingPid orig = task_pid(e.layout, e.env->task(), original_sheet());
  const double max_sheet = std::floor(rad2deg(e.layout.max_sheet_rad) + 1e-9);
  const std::vector<double> sheets = range(0, quick ? 60 : max_sheet, 5);
  std::printf("\n5. Sheet polar, %s, wind from 0, course held 120 s at each TWA and sheet (%g-%g deg, step 5),\n"
              "   mean surge u [m/s] and |AWA| [deg] of the last 40 s; law = clamp(|AWA| - 27, 0, 65) at the best\n"
              "   sheet's AWA; u law / u orig: the PID's own sheet |AWA| - 27 / the original's |AWA| / 2 each step\n"
              "   wind  TWA  |AWA|  best sheet  u best  sheets within 2 %%   law  |AWA|/2  u law  u orig\n",
              kTask, sheets.front(), sheets.back());
  bool ok = true;
  double u10 = kNaN, u20 = kNaN, worst = -1.0, worst_wind = kNaN, worst_twa = kNaN;
  for (double w : winds) {
    for (double twa : twas) {
      std::vector<Held> h;
      std::size_t b = 0;
      for (std::size_t i = 0; i < sheets.size(); ++i) {
        h.push_back(held_course(e, hold, w, twa, sheets[i]));
        if (std::isfinite(h[i].surge) && !(h[i].surge <= h[b].surge)) b = i;
      }
      double lo = sheets[b], hi = sheets[b];
      for (std::size_t i = 0; i < sheets.size(); ++i)
        if (h[i].surge >= 0.98 * h[b].surge) lo = std::min(lo, sheets[i]), hi = std::max(hi, sheets[i]);
      const double awa = h[b].awa_deg, law = std::clamp(awa - 27.0, 0.0, 65.0);
      const Held pid = held_course(e, hold, w, twa, -1.0), old = held_course(e, orig, w, twa, -1.0);
      std::printf("   %4g  %3.0f  %5.1f  %10.0f  %6.3f  %14.0f-%-3.0f  %4.1f  %7.1f  %5.3f  %6.3f\n", w, twa, awa,
                  sheets[b], h[b].surge, lo, hi, law, awa / 2.0, pid.surge, old.surge);
      if (std::abs(sheets[b] - law) > worst) worst = std::abs(sheets[b] - law), worst_wind = w, worst_twa = twa;
      if (w == 5 && twa == 50) {
        ok = ok && std::abs(sheets[b] - law) < std::abs(sheets[b] - awa / 2.0) && pid.surge > old.surge;
        for (std::size_t i = 0; i < sheets.size(); ++i) {
          if (sheets[i] == 10) u10 = h[i].surge;
          if (sheets[i] == 20) u20 = h[i].surge;
        }
      }
    }
  }
  std::printf("   best sheet - law: largest |difference| %.1f deg (%g m/s, TWA %.0f)\n"
              "   5 m/s, TWA 50: u %.3f m/s with sheet 10 deg, %.3f with 20 deg\n",
              worst, worst_wind, worst_twa, u10, u20);
  return ok;
}

}  // namespace brisa::pid_experiments
