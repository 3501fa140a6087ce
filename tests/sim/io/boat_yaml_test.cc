#include "sim/io/boat_yaml.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "sim/io/io_test_util.h"

namespace brisa {
namespace {

using test::diagnostics_of;
using test::find_key;
using test::kTinyBoatYaml;
using test::line_of;
using test::replaced;

std::vector<Diagnostic> boat_errors(const std::string& text) {
  return diagnostics_of([&] { parse_boat_params(text, "tiny.yaml"); });
}

TEST(BoatYaml, ParsesEveryKind_OfKey) {
  const BoatParams p = parse_boat_params(kTinyBoatYaml, "tiny.yaml");
  EXPECT_EQ(p.name, "tiny");
  ASSERT_EQ(p.mass_elements.size(), 2u);
  EXPECT_EQ(p.mass_elements[1].name, "keel_bulb");
  EXPECT_DOUBLE_EQ(p.mass_elements[1].mass_kg, 5.0);
  EXPECT_DOUBLE_EQ(p.mass_elements[0].cg_m.z(), 0.1);
  EXPECT_DOUBLE_EQ(p.mass_elements[0].inertia_kgm2[2], 9.0);
  EXPECT_TRUE(p.hull.added_mass_coriolis);
  EXPECT_DOUBLE_EQ(p.hull.quadratic_damping[2], 80.0);
  EXPECT_EQ(p.hydrostatics.strips_per_side, 2);
  EXPECT_EQ(p.sail.foil.table.cl, (std::vector<double>{0, 1, 0}));
  EXPECT_DOUBLE_EQ(p.rudder.foil.area_m2, 0.06);
  EXPECT_EQ(p.propeller.thrust_n.size(), 3u);
  EXPECT_DOUBLE_EQ(p.sensors.ray_scanner_m.x(), 0.9);
}

TEST(BoatYaml, LoadsAndCompilesFromFile) {
  test::TempDir dir;
  const std::string path = dir.write("tiny.yaml", kTinyBoatYaml);
  const BoatModel m = load_boat(path);
  EXPECT_DOUBLE_EQ(m.mass_kg, 25.0);
  EXPECT_EQ(m.n_strips, 4);
  EXPECT_DOUBLE_EQ(m.thrust(1), 24.02);
}

TEST(BoatYaml, UnknownKeySuggestsTheClosestKey) {
  const std::string text = replaced(kTinyBoatYaml, "    area_m2: 3.0", "    are_m2: 3.0");
  const auto ds = boat_errors(text);
  ASSERT_EQ(ds.size(), 1u) << test::all_messages(ds);  // no second "missing area_m2"
  EXPECT_EQ(ds[0].file, "tiny.yaml");
  EXPECT_EQ(ds[0].line, line_of(text, "are_m2"));
  EXPECT_EQ(ds[0].key, "sail.foil.are_m2");
  EXPECT_EQ(ds[0].value, "3.0");
  EXPECT_EQ(ds[0].rule, "unknown key; did you mean 'area_m2'?");
}

TEST(BoatYaml, UnknownKeyFarFromEveryKeyHasNoSuggestion) {
  const std::string text = std::string(kTinyBoatYaml) + "colour: red\n";
  const auto ds = boat_errors(text);
  ASSERT_EQ(ds.size(), 1u) << test::all_messages(ds);
  EXPECT_EQ(ds[0].key, "colour");
  EXPECT_EQ(ds[0].rule, "unknown key");
  EXPECT_EQ(ds[0].line, line_of(text, "colour"));
}

TEST(BoatYaml, WrongLengthInertiaIsReportedWithItsListPath) {
  const std::string text = replaced(kTinyBoatYaml, "inertia_kgm2: [0.01, 0.01, 0.01, 0, 0, 0]",
                                    "inertia_kgm2: [0.01, 0.01, 0.01]");
  const auto ds = boat_errors(text);
  ASSERT_EQ(ds.size(), 1u) << test::all_messages(ds);
  EXPECT_EQ(ds[0].key, "mass_elements[1].inertia_kgm2");
  EXPECT_EQ(ds[0].value, "[0.01, 0.01, 0.01]");
  EXPECT_EQ(ds[0].rule, "must be a list of 6 numbers");
  EXPECT_EQ(ds[0].line, line_of(text, "inertia_kgm2: [0.01"));
}

TEST(BoatYaml, RuleViolationMessageHasFileLineKeyValueAndRule) {
  const std::string text = replaced(kTinyBoatYaml, "mass_kg: 5\n", "mass_kg: -5\n");
  const auto ds = boat_errors(text);
  ASSERT_EQ(ds.size(), 1u) << test::all_messages(ds);
  EXPECT_EQ(ds[0].to_string(),
            "tiny.yaml:" + std::to_string(line_of(text, "mass_kg: -5")) +
                ": mass_elements[1].mass_kg = -5: must be > 0");
}

TEST(BoatYaml, WrongTypesAndRangesOfEachKind) {
  struct Case {
    std::string from, to, key, rule;
  };
  const Case cases[] = {
      {"grid_length_m: 2.4", "grid_length_m: long", "hydrostatics.grid_length_m", "must be a number"},
      {"grid_length_m: 2.4", "grid_length_m: \"2.4\"", "hydrostatics.grid_length_m", "must be a number"},
      {"grid_length_m: 2.4", "grid_length_m: .nan", "hydrostatics.grid_length_m", "must be a finite number"},
      {"grid_length_m: 2.4", "grid_length_m: 1e999", "hydrostatics.grid_length_m", "must be a finite number"},
      {"cg_m: [0, 0, 0.1]", "cg_m: 0.1", "mass_elements[0].cg_m", "must be a list of 3 numbers"},
      {"cg_m: [0, 0, 0.1]", "cg_m: [0, x, 0.1]", "mass_elements[0].cg_m", "must be a list of 3 numbers"},
      {"cd: [0.1, 1.2, 0.1]", "cd: [0.1, .inf, 0.1]", "sail.foil.table.cd[1]", "must be a finite number"},
      {"cl: [0, 1, 0]", "cl: 1", "sail.foil.table.cl", "must be a list of numbers"},
      {"added_mass_coriolis: true", "added_mass_coriolis: maybe", "hull.added_mass_coriolis",
       "must be true or false"},
      {"strips_per_side: 2", "strips_per_side: 2.5", "hydrostatics.strips_per_side", "must be an integer"},
      {"strips_per_side: 2", "strips_per_side: 17", "hydrostatics.strips_per_side", "must be in [1, 16]"},
      {"max_angle_deg: 90", "max_angle_deg: 190", "boom.max_angle_deg", "must be in [0, 180]"},
      {"damping_nms: 0.5", "damping_nms: -0.5", "boom.damping_nms", "must be >= 0"},
      {"name: tiny", "name: [a, b]", "name", "must be a string"},
      {"    table: {angle_deg: [0, 180]", "    table: 5\n    xtable: {angle_deg: [0, 180]", "rudder.foil.table",
       "must be a map of keys"},
      {"mass_elements:\n", "mass_elements: 3\nold_elements:\n", "mass_elements", "must be a list"},
  };
  for (const auto& c : cases) {
    const std::string text = replaced(kTinyBoatYaml, c.from, c.to);
    const auto ds = boat_errors(text);
    const auto d = find_key(ds, c.key);
    ASSERT_TRUE(d) << c.to << "\n" << test::all_messages(ds);
    EXPECT_EQ(d->rule, c.rule) << c.to;
    EXPECT_EQ(d->line, line_of(text, c.to)) << c.to;
  }
}

TEST(BoatYaml, MissingKeyPointsAtItsMap) {
  const std::string text = replaced(kTinyBoatYaml, "  rate_dps: 22.92\n", "");
  const auto ds = boat_errors(text);
  ASSERT_EQ(ds.size(), 1u) << test::all_messages(ds);
  EXPECT_EQ(ds[0].key, "rudder.rate_dps");
  EXPECT_EQ(ds[0].rule, "missing required key");
  EXPECT_EQ(ds[0].line, line_of(text, "rudder:"));
}

TEST(BoatYaml, SeveralProblemsAreReportedTogetherInLineOrder) {
  std::string text = replaced(kTinyBoatYaml, "water_density_kgm3: 997", "water_density_kgm3: 0");
  text = replaced(text, "mass_kg: 20", "mass_kg: twenty");
  text = replaced(text, "  sheet_rate_dps: 28.65", "  sheet_rate_dsp: 28.65");
  try {
    parse_boat_params(text, "tiny.yaml");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const auto& ds = e.diagnostics();
    ASSERT_EQ(ds.size(), 3u) << e.what();
    EXPECT_EQ(ds[0].key, "mass_elements[0].mass_kg");
    EXPECT_EQ(ds[1].key, "hydrostatics.water_density_kgm3");
    EXPECT_EQ(ds[2].key, "boom.sheet_rate_dsp");
    EXPECT_EQ(ds[2].rule, "unknown key; did you mean 'sheet_rate_dps'?");
    // what() lists every problem, one a line
    EXPECT_NE(std::string(e.what()).find("must be > 0"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("must be a number"), std::string::npos);
  }
}

TEST(BoatYaml, DuplicateKeyIsAnError) {
  const std::string text = std::string(kTinyBoatYaml) + "name: again\n";
  const auto ds = boat_errors(text);
  ASSERT_EQ(ds.size(), 1u) << test::all_messages(ds);
  EXPECT_EQ(ds[0].rule, "duplicate key");
  EXPECT_EQ(ds[0].line, line_of(text, "name: again"));
}

TEST(BoatYaml, MalformedYamlGivesOneDiagnosticWithTheParserLine) {
  const std::string text = "name: tiny\nhull:\n  added_mass: [1, 2, 3\n  linear_damping: [1]\n";
  const auto ds = boat_errors(text);
  ASSERT_EQ(ds.size(), 1u) << test::all_messages(ds);
  EXPECT_EQ(ds[0].file, "tiny.yaml");
  EXPECT_GE(ds[0].line, 3);
  EXPECT_EQ(ds[0].rule.rfind("invalid YAML: ", 0), 0u) << ds[0].rule;
}

TEST(BoatYaml, EmptyOrNonMapDocumentIsAnError) {
  EXPECT_EQ(boat_errors("").size(), 1u);
  const auto ds = boat_errors("- 1\n- 2\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_NE(ds[0].rule.find("must be a map"), std::string::npos);
}

TEST(BoatYaml, MissingFileNamesThePath) {
  const auto ds = diagnostics_of([] { load_boat_params("/nonexistent/brisa/boat.yaml"); });
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].file, "/nonexistent/brisa/boat.yaml");
  EXPECT_EQ(ds[0].rule, "file not found");
}

TEST(BoatYaml, CompileProblemsPointAtTheLineOfTheirKey) {
  test::TempDir dir;
  const std::string text = replaced(kTinyBoatYaml, "thrust_n: [-9.6, 0, 24.02]", "thrust_n: [0, 24.02]");
  const std::string path = dir.write("tiny.yaml", text);
  const auto ds = diagnostics_of([&] { load_boat(path); });
  const auto d = find_key(ds, "propeller.thrust_n");
  ASSERT_TRUE(d) << test::all_messages(ds);
  EXPECT_EQ(d->file, path);
  EXPECT_EQ(d->line, line_of(text, "thrust_n"));
}

TEST(BoatYaml, UnphysicalMassPropertiesAreRejected) {
  // added mass and damping are positive numbers (a negative one adds energy)
  for (const char* key : {"added_mass", "linear_damping", "quadratic_damping"}) {
    const std::string from = std::string(key) == "added_mass"       ? "added_mass: [1, 10"
                             : std::string(key) == "linear_damping" ? "linear_damping: [5, 20"
                                                                    : "quadratic_damping: [10, 40";
    const std::string to = std::string(key) == "added_mass"       ? "added_mass: [-1, 10"
                           : std::string(key) == "linear_damping" ? "linear_damping: [-5, 20"
                                                                  : "quadratic_damping: [-10, 40";
    const auto ds = boat_errors(replaced(kTinyBoatYaml, from, to));
    const auto d = find_key(ds, std::string("hull.") + key + "[0]");
    ASSERT_TRUE(d) << key << "\n" << test::all_messages(ds);
    EXPECT_EQ(d->rule, "must be >= 0") << key;
  }
  // found when the boat compiles, at the line of their key
  struct Case {
    std::string from, to, key, rule_start, line_of;
  };
  const Case cases[] = {
      {"inertia_kgm2: [2, 8, 9, 0, 0, 0]", "inertia_kgm2: [2, 8, 11, 0, 0, 0]", "mass_elements[0].inertia_kgm2",
       "principal moments 2, 8, 11 break the triangle inequality", "inertia_kgm2: [2, 8, 11"},
      {"inertia_kgm2: [0.01, 0.01, 0.01, 0, 0, 0]", "inertia_kgm2: [0.01, 0.01, -0.01, 0, 0, 0]",
       "mass_elements[1].inertia_kgm2", "a principal moment is negative", "inertia_kgm2: [0.01, 0.01, -0.01"},
  };
  test::TempDir dir;
  for (const auto& c : cases) {
    const std::string text = replaced(kTinyBoatYaml, c.from, c.to);
    const std::string path = dir.write("tiny.yaml", text);
    const auto ds = diagnostics_of([&] { load_boat(path); });
    const auto d = find_key(ds, c.key);
    ASSERT_TRUE(d) << c.to << "\n" << test::all_messages(ds);
    EXPECT_EQ(d->rule.rfind(c.rule_start, 0), 0u) << d->rule;
    EXPECT_EQ(d->line, line_of(text, c.line_of)) << c.to;
    EXPECT_EQ("inertia_kgm2: " + d->value, c.to);  // the six numbers, as written
  }
  // the rule a boat file's compilation gives for `key`
  const auto compile_rule = [&](const std::string& text, const std::string& key) {
    const std::string path = dir.write("case.yaml", text);
    const auto d = find_key(diagnostics_of([&] { load_boat(path); }), key);
    return d ? d->rule : std::string("(no problem at ") + key + ")";
  };
  // a moment just under zero (-1 % of the largest) is not rounding
  EXPECT_EQ(compile_rule(replaced(kTinyBoatYaml, "inertia_kgm2: [2, 8, 9, 0, 0, 0]", "inertia_kgm2: [-0.09, 8, 8, 0, 0, 0]"),
                         "mass_elements[0].inertia_kgm2")
                .rfind("a principal moment is negative", 0),
            0u);
  // one point mass off the axes (the body origin not at it) and no rotational added mass:
  // M_RB + M_A is singular, though rounding leaves Cholesky a tiny positive pivot
  std::string point = replaced(kTinyBoatYaml, "inertia_kgm2: [2, 8, 9, 0, 0, 0]", "inertia_kgm2: [0, 0, 0, 0, 0, 0]");
  point = replaced(point, "  - name: keel_bulb\n    mass_kg: 5\n    cg_m: [0, 0, 0.5]\n    inertia_kgm2: [0.01, 0.01, 0.01, 0, 0, 0]\n", "");
  point = replaced(point, "cg_m: [0, 0, 0.1]", "cg_m: [-0.13, 0, -0.1]");
  point = replaced(point, "added_mass: [1, 10, 20, 1, 2, 3]", "added_mass: [1, 10, 20, 0, 0, 0]");
  const std::string point_rule = compile_rule(point, "mass_elements");
  EXPECT_EQ(point_rule.rfind("M_RB + M_A is not positive definite", 0), 0u) << point_rule;
  // two point masses on the z axis with no added mass in yaw: no mass about z
  std::string text = replaced(kTinyBoatYaml, "inertia_kgm2: [2, 8, 9, 0, 0, 0]", "inertia_kgm2: [0, 0, 0, 0, 0, 0]");
  text = replaced(text, "inertia_kgm2: [0.01, 0.01, 0.01, 0, 0, 0]", "inertia_kgm2: [0, 0, 0, 0, 0, 0]");
  text = replaced(text, "added_mass: [1, 10, 20, 1, 2, 3]", "added_mass: [1, 10, 20, 1, 2, 0]");
  const std::string path = dir.write("tiny.yaml", text);
  const auto ds = diagnostics_of([&] { load_boat(path); });
  const auto d = find_key(ds, "mass_elements");
  ASSERT_TRUE(d) << test::all_messages(ds);
  EXPECT_EQ(d->rule.rfind("M_RB + M_A is not positive definite", 0), 0u) << d->rule;
  EXPECT_EQ(d->line, line_of(text, "mass_elements:"));
  // heavier than the fully immersed strips carry: no equilibrium to start from
  const std::string heavy = replaced(kTinyBoatYaml, "mass_kg: 20", "mass_kg: 2000");
  const std::string heavy_path = dir.write("heavy.yaml", heavy);
  const auto dh = find_key(diagnostics_of([&] { load_boat(heavy_path); }), "mass_elements");
  ASSERT_TRUE(dh);
  EXPECT_EQ(dh->value, "2005 kg");
  EXPECT_EQ(dh->rule.rfind("the boat sinks: its weight 19669", 0), 0u) << dh->rule;
  // the CG far off the grid's centre: the Newton solve from upright finds no
  // attitude that balances it (a metre off the centre line, the boat floats heeled)
  std::string off = replaced(kTinyBoatYaml, "cg_m: [0, 0, 0.1]", "cg_m: [3, 3, 0.1]");
  off = replaced(off, "mass_kg: 20", "mass_kg: 100");
  const std::string off_rule = compile_rule(off, "mass_elements");
  EXPECT_EQ(off_rule.rfind("no calm-water equilibrium found: after 50 Newton steps from upright", 0), 0u) << off_rule;
  const std::string heeled = replaced(off, "cg_m: [3, 3, 0.1]", "cg_m: [0, 1, 0.1]");
  EXPECT_EQ(compile_rule(heeled, "mass_elements"), "(no problem at mass_elements)");
}

TEST(BoatYaml, BadRayScannerKeysNameTheirLineAndRule) {
  struct Case {
    std::string from, to, key, rule;
  };
  const Case cases[] = {
      {"ray_scanner_rate_hz: 40", "ray_scanner_rate_hz: 0", "sensors.ray_scanner_rate_hz", "must be > 0"},
      {"ray_scanner_noise_m: 0.01", "ray_scanner_noise_m: -0.01", "sensors.ray_scanner_noise_m", "must be >= 0"},
      {"ray_scanner_min_range_m: 0.1", "ray_scanner_min_range_m: -1", "sensors.ray_scanner_min_range_m",
       "must be >= 0"},
      {"ray_scanner_max_range_m: 60", "ray_scanner_max_range_m: far", "sensors.ray_scanner_max_range_m",
       "must be a number"},
      {"ray_scanner_rate_hz: 40", "ray_scaner_rate_hz: 40", "sensors.ray_scaner_rate_hz",
       "unknown key; did you mean 'ray_scanner_rate_hz'?"},
  };
  for (const auto& c : cases) {
    const std::string text = replaced(kTinyBoatYaml, c.from, c.to);
    const auto ds = boat_errors(text);
    const auto d = find_key(ds, c.key);
    ASSERT_TRUE(d) << c.to << "\n" << test::all_messages(ds);
    EXPECT_EQ(d->rule, c.rule) << c.to;
    EXPECT_EQ(d->file, "tiny.yaml");
    EXPECT_EQ(d->line, line_of(text, c.to)) << c.to;
  }
  // a missing key points at its map
  const std::string missing = replaced(kTinyBoatYaml, "  ray_scanner_rate_hz: 40\n", "");
  const auto dm = find_key(boat_errors(missing), "sensors.ray_scanner_rate_hz");
  ASSERT_TRUE(dm);
  EXPECT_EQ(dm->rule, "missing required key");
  EXPECT_EQ(dm->line, line_of(missing, "sensors:"));
  // min range >= max range: found when the boat compiles, at the min key's line
  test::TempDir dir;
  const std::string text = replaced(kTinyBoatYaml, "ray_scanner_min_range_m: 0.1", "ray_scanner_min_range_m: 60");
  const std::string path = dir.write("tiny.yaml", text);
  const auto ds = diagnostics_of([&] { load_boat(path); });
  const auto d = find_key(ds, "sensors.ray_scanner_min_range_m");
  ASSERT_TRUE(d) << test::all_messages(ds);
  EXPECT_EQ(d->file, path);
  EXPECT_EQ(d->line, line_of(text, "ray_scanner_min_range_m: 60"));
  EXPECT_EQ(d->value, "60");
  EXPECT_EQ(d->rule, "must be < sensors.ray_scanner_max_range_m (60)");
}

TEST(BoatYaml, ShippedEboatScannerIsTheOriginals) {
  const BoatParams p = load_boat_params(BRISA_DATA_DIR "/boats/eboat.yaml");
  EXPECT_EQ(p.sensors.ray_scanner_rate_hz, 40.0);  // spec §7
  EXPECT_EQ(p.sensors.ray_scanner_noise_m, 0.01);
  EXPECT_EQ(p.sensors.ray_scanner_min_range_m, 0.1);
  EXPECT_EQ(p.sensors.ray_scanner_max_range_m, 60.0);
}

TEST(BoatYaml, WrittenParametersReadBackIdentically) {
  const BoatParams p = parse_boat_params(kTinyBoatYaml, "tiny.yaml");
  const std::string text = boat_params_yaml(p);
  const BoatParams q = parse_boat_params(text, "written.yaml");
  EXPECT_EQ(boat_params_yaml(q), text);
  EXPECT_EQ(q.mass_elements[1].inertia_kgm2, p.mass_elements[1].inertia_kgm2);
  EXPECT_EQ(q.sail.foil.table.cd, p.sail.foil.table.cd);
  EXPECT_EQ(q.sensors.ray_scanner_m, p.sensors.ray_scanner_m);
}

TEST(BoatYaml, ResolvesNamesAndPaths) {
  {
    test::EnvGuard env("BRISA_DATA_DIR", "/opt/brisa-data");
    EXPECT_EQ(resolve_boat_path("eboat", "/somewhere"), "/opt/brisa-data/boats/eboat.yaml");
  }
  {
    test::EnvGuard env("BRISA_DATA_DIR", "");  // empty: the build's data dir
    EXPECT_EQ(resolve_boat_path("eboat", ""),
              (std::filesystem::path(BRISA_DATA_DIR) / "boats/eboat.yaml").lexically_normal().string());
  }
  EXPECT_EQ(resolve_boat_path("my.yaml", "/scen"), "/scen/my.yaml");
  EXPECT_EQ(resolve_boat_path("../boats/b.yaml", "/work/scen"), "/work/boats/b.yaml");
  EXPECT_EQ(resolve_boat_path("sub/b", "/scen"), "/scen/sub/b");
  EXPECT_EQ(resolve_boat_path("/abs/b.yaml", "/scen"), "/abs/b.yaml");
  EXPECT_EQ(resolve_boat_path("b.yaml", ""), "b.yaml");
}

TEST(BoatYaml, ShippedEboatLoadsAndCompiles) {
  const std::string path = std::string(BRISA_DATA_DIR) + "/boats/eboat.yaml";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not written yet";
  const BoatModel m = load_boat(path);
  EXPECT_GT(m.mass_kg, 0.0);
}

}  // namespace
}  // namespace brisa
