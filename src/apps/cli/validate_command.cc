// brisa validate [--out DIR] [--quick] [--boat FILE]: reruns the
// manoeuvring experiments (src/validation, data/validation/*.yaml), writes
// DIR/validation.json (every check with its source and rule, and the
// series), then draws the figures and DIR/report.md with the Python
// module (python3 -m brisa.plots DIR). Exit 0 when every check passes, 4
// when one fails (docs/cli.md, docs/validation.md).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "apps/cli/cli_common.h"
#include "apps/cli/output_dir.h"
#include "sim/io/boat_yaml.h"
#include "validation/experiments.h"

namespace brisa::cli {

namespace {

struct ValidateOptions {
  std::string out = "out/validation";
  std::string boat;
  bool quick = false;
  bool no_plots = false;
};

using Json = nlohmann::ordered_json;

Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

Json check_json(const validation::Check& c) {
  return {{"name", c.name}, {"figure", c.source}, {"value", number(c.value)}, {"unit", c.unit},
          {"expected", c.expected}, {"pass", c.pass}};
}

Json experiment_json(const validation::Experiment& e) {
  Json j = {{"id", e.id}, {"title", e.title}, {"figure", e.figure}, {"scenario", e.scenario}, {"passed", e.passed()}};
  j["checks"] = Json::array();
  for (const auto& c : e.checks) j["checks"].push_back(check_json(c));
  j["values"] = Json::object();
  for (const auto& v : e.values) j["values"][v.name] = {{"value", number(v.value)}, {"unit", v.unit}};
  j["panels"] = Json::array();
  for (const auto& p : e.panels) {
    Json pj = {{"title", p.title}, {"x_label", p.x_label}, {"y_label", p.y_label}, {"kind", p.kind}};
    pj["series"] = Json::array();
    for (const auto& s : p.series) {
      Json x = Json::array(), y = Json::array();
      for (double v : s.x) x.push_back(number(v));
      for (double v : s.y) y.push_back(number(v));
      pj["series"].push_back({{"label", s.label}, {"x", x}, {"y", y}});
    }
    j["panels"].push_back(pj);
  }
  return j;
}

// Figures and report.md by the Python package; "" on success, else why not.
std::string draw_figures(const std::filesystem::path& dir) {
  const std::string cmd = python_module_command("brisa.plots '" + dir.string() + "'");
  if (cmd.empty()) return "the Python module was not built";
  const int rc = std::system(cmd.c_str());
  return rc == 0 ? "" : "python3 -m brisa.plots failed (exit " + std::to_string(rc) + ")";
}

int run_validate(const ValidateOptions& o) {
  if (const std::string problem = not_a_directory_problem(output_dir_path(o.out)); !problem.empty()) {
    print_error(problem);  // before the experiments
    return kUsage;
  }
  const std::string boat_file = o.boat.empty() ? resolve_boat_path("eboat", "") : o.boat;
  const BoatModel boat = load_boat(boat_file);
  validation::Context ctx{&boat, (std::filesystem::path(brisa_data_dir()) / "validation").string(), o.quick};
  const auto t0 = std::chrono::steady_clock::now();
  const auto experiments = validation::run_suite(ctx);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  Json j = {{"brisa_version", BRISA_VERSION}, {"quick", o.quick}, {"boat", boat_file}, {"wall_s", wall}};
  int failed = 0, total = 0;
  j["checks"] = Json::array();
  for (const auto& e : experiments)
    for (const auto& c : e.checks) {
      Json cj = check_json(c);
      cj["experiment"] = e.id;
      j["checks"].push_back(cj);
      ++total;
      failed += !c.pass;
    }
  j["passed"] = failed == 0;
  j["experiments"] = Json::array();
  for (const auto& e : experiments) j["experiments"].push_back(experiment_json(e));

  const std::filesystem::path dir = output_dir_path(o.out);
  std::filesystem::create_directories(dir);
  write_text_file(dir / "validation.json", j.dump(1) + "\n");
  for (const auto& e : experiments)
    for (const auto& c : e.checks)
      std::printf("%s  %-52s %12.4g %-8s expected %s\n", c.pass ? "pass" : "FAIL", c.name.c_str(), c.value,
                  c.unit.c_str(), c.expected.c_str());
  std::printf("brisa validate: %d of %d checks passed (%s, %.1f s); results in %s/validation.json\n",
              total - failed, total, o.quick ? "quick" : "full", wall, dir.string().c_str());
  if (!o.no_plots) {
    const std::string problem = draw_figures(dir);
    if (problem.empty())
      std::printf("report: %s/report.md\n", dir.string().c_str());
    else
      print_warning("no figures: " + problem);
  }
  return failed == 0 ? kOk : kChecksFailed;
}

}  // namespace

Action add_validate_command(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* sub = app.add_subcommand("validate", "Rerun the manoeuvring experiments and check the physics");
  sub->add_option("--out", o->out, "Output directory (default out/validation)")->type_name("DIR");
  sub->add_flag("--quick", o->quick, "The reduced set (under a minute)");
  sub->add_option("--boat", o->boat, "Boat file to validate (default: the E-Boat)")->type_name("FILE");
  sub->add_flag("--no-plots", o->no_plots, "Write validation.json only");
  return [o] { return run_validate(*o); };
}

}  // namespace brisa::cli
