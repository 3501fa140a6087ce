// Boat files: read through the visit() functions of sim/model/params.h, so
// every key is required and unknown keys are errors.
#include "sim/io/boat_yaml.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "core/units.h"
#include "sim/io/yaml_reader.h"
#include "sim/io/yaml_writer.h"
#include "sim/physics/hydrostatics.h"

namespace brisa {

namespace {

BoatParams parse_into(const std::string& text, YamlDiagnostics& d) {
  BoatParams p;
  YAML::Node root;
  if (!parse_yaml(text, d, root) || !check_root_map(root, d)) return p;
  try {
    YamlMap m(d, root, "", 1, /*required=*/true);
    visit(m, p);
    m.finish();
  } catch (const YAML::Exception& e) {
    d.add(0, "", "", std::string("invalid YAML: ") + e.what());
  }
  return p;
}

BoatParams load_into(const std::string& path, YamlDiagnostics& d) {
  std::string text;
  if (!read_text_file(path, text, d)) return {};
  return parse_into(text, d);
}

bool ends_with(const std::string& s, std::string_view tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string three_digits(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

// The calm-water equilibrium every simulation starts from exists (a boat
// whose CG is far off the grid's centre may find none and would start out
// of balance).
void refuse_without_equilibrium(const BoatModel& m, const std::string& path, const YamlDiagnostics& d) {
  const HydrostaticSolution eq = solve_hydrostatic_equilibrium(m);
  if (eq.converged) return;
  const Vec3& x = eq.z_phi_theta;
  const std::string cg = "CG [" + three_digits(m.r_g.x()) + ", " + three_digits(m.r_g.y()) + ", " +
                         three_digits(m.r_g.z()) + "] m";
  throw InputError({{path, d.line_of("mass_elements"), "mass_elements", cg,
                     "no calm-water equilibrium found: after " + std::to_string(kHydrostaticIterations) +
                         " Newton steps from upright the heave force and roll and pitch moments are still " +
                         three_digits(eq.residual) + " N, N m (at roll " + three_digits(rad2deg(x[1])) +
                         " deg, pitch " + three_digits(rad2deg(x[2])) +
                         " deg); bring the CG closer to the hydrostatics grid's centre"}});
}

}  // namespace

BoatParams parse_boat_params(const std::string& yaml_text, const std::string& file_name) {
  YamlDiagnostics d(file_name);
  BoatParams p = parse_into(yaml_text, d);
  d.throw_if_any();
  return p;
}

BoatParams load_boat_params(const std::string& path) {
  YamlDiagnostics d(path);
  BoatParams p = load_into(path, d);
  d.throw_if_any();
  return p;
}

BoatModel load_boat(const std::string& path) {
  YamlDiagnostics d(path);
  const BoatParams p = load_into(path, d);
  d.throw_if_any();
  try {
    BoatModel m = compile_boat_model(p, path);
    refuse_without_equilibrium(m, path, d);
    return m;
  } catch (const InputError& e) {
    // point the compile-time problems at the line of their key
    std::vector<Diagnostic> ds = e.diagnostics();
    for (auto& x : ds) {
      x.file = path;
      if (x.line == 0) x.line = d.line_of(x.key);
    }
    throw InputError(std::move(ds));
  }
}

std::string brisa_data_dir() {
  const char* env = std::getenv("BRISA_DATA_DIR");
  std::string dir = env && *env ? env : BRISA_DATA_DIR;
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();  // ".../data/" is ".../data" (its parent is the repo)
  return dir;
}

bool is_boat_name(const std::string& boat) {
  return boat.find('/') == std::string::npos && !ends_with(boat, ".yaml") && !ends_with(boat, ".yml");
}

std::string resolve_boat_path(const std::string& boat, const std::string& relative_to_dir) {
  namespace fs = std::filesystem;
  if (is_boat_name(boat))
    return (fs::path(brisa_data_dir()) / "boats" / (boat + ".yaml")).lexically_normal().string();
  fs::path p(boat);
  if (p.is_relative() && !relative_to_dir.empty()) p = fs::path(relative_to_dir) / p;
  return p.lexically_normal().string();
}

std::string boat_params_yaml(const BoatParams& params) {
  BoatParams p = params;  // visit() takes a mutable reference
  YAML::Emitter out;
  out << YAML::BeginMap;
  YamlWriter w(out);
  visit(w, p);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace brisa
