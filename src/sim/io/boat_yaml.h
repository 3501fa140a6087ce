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

/// Directory of the shipped data: $BRISA_DATA_DIR if set, else the build's data/.
std::string brisa_data_dir();

/// True for a boat name (no '/', no .yaml/.yml suffix) rather than a path.
bool is_boat_name(const std::string& boat);

/// The parameters as a boat file (every key; parse_boat_params reads it back).
std::string boat_params_yaml(const BoatParams& params);

}  // namespace brisa
