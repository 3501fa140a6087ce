// brisa check SCENARIO: validates a scenario (and its boat file) without running it.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "apps/cli/cli_common.h"
#include "sim/io/boat_yaml.h"
#include "sim/io/scenario.h"
#include "sim/scenario_runner.h"

namespace brisa::cli {

namespace {

int run_check(const std::string& path) {
  const Scenario s = load_scenario(path);
  const BoatModel model = load_boat(s.boat_file);
  try {
    World world = make_world(s, model.gravity);  // what the runner builds first
    Weather w(weather_spec(s), 0, model.gravity);
    w.start(0.0, Vec2(s.start.north_m, s.start.east_m), world);  // builds the sea from the wind
  } catch (const std::invalid_argument& e) {
    print_error(s.file + ": " + e.what());
    return kBadInput;
  }
  std::printf("ok: %s\n", path.c_str());
  return kOk;
}

}  // namespace

Action add_check_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("check", "Validate a scenario file (and its boat file); exit 0 or 3");
  sub->add_option("SCENARIO", *path, "Scenario file (YAML)")->required()->type_name("FILE");
  return [path] { return run_check(*path); };
}

}  // namespace brisa::cli
