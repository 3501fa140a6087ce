// brisa_pid_experiments [--quick]: the sailing PID's measured figures of
// docs/agents.md, each from a fixed set-up (no random draw is used):
//  1. the upwind VMG sweep (Eboat62-v0 via WaypointEnv, the course held at
//     each TWA and sheet) behind beat_angle_rad;
//  2. a forced change of tack on a beating boat (tack or gybe) behind
//     tack_min_surge_mps;
//  3. the wind sensor's AWA on a held course in the pid_triangle scenario's
//     sea and in calm water, and the filtered apparent wind the sheet uses;
//  4. bearing away at 4 m/s of wind with the rudder held at 30-60 deg (why
//     the heading loop stops at rudder_limit_rad = 35 deg);
//  5. the sheet polar (best fixed sheet at each TWA, 3 and 5 m/s of wind)
//     behind the sheet law |AWA| - 27 deg.
// The course is held by the sailing PID itself, steering at a waypoint 10 km
// away with beat_angle_rad = 0 (never beats, so it steers straight at it).
// --quick: coarse sweeps and fewer winds in tables 1, 2 and 5 (the ctest check).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "common.h"

using namespace brisa::pid_experiments;

int main(int argc, char** argv) {
  CLI::App app{"The sailing PID's experiments of docs/agents.md (VMG sweep, forced tack / gybe, AWA in a sea, "
               "rudder angle bearing away, sheet polar)"};
  bool quick = false;
  app.add_flag("--quick", quick, "coarse sweeps, fewer winds (a few seconds)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {  // --help: 0; a bad option: 2 (usage, as brisa)
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    const bool vmg_ok = vmg_sweep(quick);
    const bool change_ok = forced_changes(quick);
    bool filter_ok = false;
    const bool awa_ok = sea_awa(filter_ok);
    const bool rudder_ok = rudder_turns();
    const bool sheet_ok = sheet_polar(quick);
    std::printf("\nchecks: best beat angle in 45-65 deg at every wind: %s; tacks from >= %.2f m/s make the course, "
                "gybes always: %s; the sea widens the AWA (10-90 %%) by > 5 deg: %s; the filter narrows it by > 10 deg: "
                "%s; at 4 m/s 30 deg of rudder is downwind in <= 30 s, 60 deg turns at < half its rate: %s; "
                "close-hauled the best sheet is nearer |AWA| - 27 than |AWA|/2, which is slower: %s\n",
                vmg_ok ? "pass" : "FAIL", PidParams{}.tack_min_surge_mps, change_ok ? "pass" : "FAIL", awa_ok ? "pass" : "FAIL",
                filter_ok ? "pass" : "FAIL", rudder_ok ? "pass" : "FAIL", sheet_ok ? "pass" : "FAIL");
    return vmg_ok && change_ok && awa_ok && filter_ok && rudder_ok && sheet_ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "brisa_pid_experiments: error: %s\n", e.what());
    return 1;
  }
}
