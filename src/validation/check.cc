#include "validation/check.h"

#include <cmath>
#include <cstdio>

namespace brisa::validation {

std::string format_value(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

Check in_range(std::string name, std::string source, double value, std::string unit, double lo, double hi) {
  return {std::move(name), std::move(source), value, std::move(unit), "[" + format_value(lo) + ", " + format_value(hi) + "]",
          std::isfinite(value) && value >= lo && value <= hi};
}

Check at_most(std::string name, std::string source, double value, std::string unit, double hi) {
  return {std::move(name), std::move(source), value, std::move(unit), "<= " + format_value(hi),
          std::isfinite(value) && value <= hi};
}

Check at_least(std::string name, std::string source, double value, std::string unit, double lo) {
  return {std::move(name), std::move(source), value, std::move(unit), ">= " + format_value(lo),
          std::isfinite(value) && value >= lo};
}

Check rule(std::string name, std::string source, double value, std::string unit, std::string expected, bool pass) {
  return {std::move(name), std::move(source), value, std::move(unit), std::move(expected),
          pass && !std::isnan(value)};
}

bool Experiment::passed() const {
  for (const auto& c : checks)
    if (!c.pass) return false;
  return true;
}

}  // namespace brisa::validation
