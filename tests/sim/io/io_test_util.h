// Helpers for the sim/io tests: a small complete boat file, temporary
// directories, an environment-variable guard and diagnostic lookup.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <unistd.h>

#include "core/error.h"

namespace brisa::test {

/// A tiny but complete boat file (every key, valid, compiles).
inline const char* kTinyBoatYaml = R"(name: tiny
mass_elements:
  - name: hull
    mass_kg: 20
    cg_m: [0, 0, 0.1]
    inertia_kgm2: [2, 8, 9, 0, 0, 0]
  - name: keel_bulb
    mass_kg: 5
    cg_m: [0, 0, 0.5]
    inertia_kgm2: [0.01, 0.01, 0.01, 0, 0, 0]
hull:
  added_mass: [1, 10, 20, 1, 2, 3]
  added_mass_coriolis: true
  linear_damping: [5, 20, 40, 2, 4, 6]
  quadratic_damping: [10, 40, 80, 1, 2, 3]
  astern_surge_damping_factor: 1.5
hydrostatics:
  water_density_kgm3: 997
  gravity_mps2: 9.81
  strips_per_side: 2
  grid_length_m: 2.4
  grid_width_m: 0.9
  strip_radius_m: 0.4
  grid_center_m: [0, 0, 0.2]
sail:
  foil:
    area_m2: 3.0
    fluid_density_kgm3: 1.225
    table: {angle_deg: [0, 90, 180], cl: [0, 1, 0], cd: [0.1, 1.2, 0.1]}
  boom_pivot_m: [0.3, 0, -1.0]
  ce_along_boom_m: 0.5
  ce_above_boom_m: 1.2
boom:
  inertia_kgm2: 1.0
  damping_nms: 0.5
  mass_kg: 2.0
  cg_along_boom_m: 0.6
  max_angle_deg: 90
  sheet_rate_dps: 28.65
rudder:
  foil:
    area_m2: 0.06
    fluid_density_kgm3: 997
    table: {angle_deg: [0, 180], cl: [0, 0], cd: [0.05, 0.05]}
  cp_m: [-1.1, 0, 0.3]
  max_angle_deg: 60
  rate_dps: 22.92
keel:
  foil:
    area_m2: 0.12
    fluid_density_kgm3: 997
    table: {angle_deg: [0, 180], cl: [0, 0], cd: [0.05, 0.05]}
  cp_m: [0, 0, 0.4]
propeller:
  position_m: [-1.2, 0, 0.2]
  max_level: 1
  thrust_n: [-9.6, 0, 24.02]
windage: {frontal_area_m2: 0.3, lateral_area_m2: 0.6, drag_coefficient: 0.8, centre_m: [0, 0, -0.5]}
sensors:
  wind_sensor_m: [0, 0, -2]
  wind_rate_hz: 10
  wind_speed_noise_mps: 0
  wind_angle_noise_deg: 0
  gps_antenna_m: [0, 0, -0.5]
  gps_rate_hz: 1
  gps_horizontal_noise_m: 0
  imu_m: [0, 0, 0]
  imu_rate_hz: 50
  imu_attitude_noise_deg: 0
  imu_gyro_noise_dps: 0
  imu_accel_noise_mps2: 0
  speed_log_rate_hz: 1
  speed_log_noise_mps: 0
  sensor_array_period_s: 2
  ray_scanner_m: [0.9, 0, 0]
  ray_scanner_rate_hz: 40
  ray_scanner_noise_m: 0.01
  ray_scanner_min_range_m: 0.1
  ray_scanner_max_range_m: 60
)";

/// 1-based line of the first occurrence of `needle` in `text` (0 if absent).
inline int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  if (pos == std::string::npos) return 0;
  int line = 1;
  for (std::size_t i = 0; i < pos; ++i)
    if (text[i] == '\n') ++line;
  return line;
}

/// `text` with the first `from` replaced by `to` (the test fails if absent).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "fixture has no '" << from << "'";
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

/// The diagnostics of an InputError thrown by f (empty if none was thrown).
template <class F>
std::vector<Diagnostic> diagnostics_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  return {};
}

/// The diagnostic for a key path, if any.
inline std::optional<Diagnostic> find_key(const std::vector<Diagnostic>& ds, const std::string& key) {
  for (const auto& d : ds)
    if (d.key == key) return d;
  return std::nullopt;
}

inline std::string all_messages(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += d.to_string() + "\n";
  return s;
}

/// A fresh directory under the system temp dir, removed at the end.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "brisa_io_XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) ADD_FAILURE() << "mkdtemp failed";
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// Writes a file (creating directories) and returns its path.
  std::string write(const std::string& relative, const std::string& text) const {
    const auto p = path_ / relative;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }

 private:
  std::filesystem::path path_;
};

/// Sets an environment variable for the lifetime of the guard.
class EnvGuard {
 public:
  EnvGuard(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~EnvGuard() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }
  EnvGuard(const EnvGuard&) = delete;
  EnvGuard& operator=(const EnvGuard&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

}  // namespace brisa::test
