#include "core/error.h"

namespace brisa {

std::string Diagnostic::to_string() const {
  std::string s = file;
  if (line > 0) {
    s.push_back(':');
    s.append(std::to_string(line));
  }
  s += ": ";
  if (!key.empty()) {
    s += key;
    if (!value.empty()) {
      s.append(" = ");
      s.append(value);
    }
    s += ": ";
  }
  s += rule;
  return s;
}

namespace {
std::string join(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) {
    if (!s.empty()) s += "\n";
    s += d.to_string();
  }
  return s;
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace brisa
