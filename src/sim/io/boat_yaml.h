// Boat files (data/boats/*.yaml): the only place where they are parsed.
#pragma once

#include <string>

#include "sim/model/boat_model.h"

namespace brisa {

/// Parses a boat file into parameters; throws InputError with every problem.
BoatParams load_boat_params(const std::string& path);
BoatParams parse_boat_params(const std::string& yaml_text, const std::string& file_name);

/// Loads and compiles a boat file.
BoatModel load_boat(const std::string& path);

/// Resolves a boat reference: a name in data/boats/ (eboat -> .../eboat.yaml)
/// or a path (absolute, or relative to `relative_to_dir`).
std::string resolve_boat_path(const std::string& boat, const std::string& relative_to_dir);

}  // namespace brisa
