// Boundary errors: every problem found in an input file is collected as a
// Diagnostic (file:line, key path, value, rule) and reported together.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace brisa {

struct Diagnostic {
  std::string file;   ///< path as given by the user
  int line = 0;       ///< 1-based; 0 when unknown
  std::string key;    ///< dotted key path, e.g. "sail.area_m2"
  std::string value;  ///< offending value as written ("" if missing)
  std::string rule;   ///< what was expected, e.g. "must be > 0"

  /// "file:line: key = value: rule"
  std::string to_string() const;
};

/// Thrown by the loaders in sim/io when a file has one or more problems.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace brisa
