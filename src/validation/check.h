// Validation checks and the series behind the figures of `brisa validate`
// (docs/validation.md). A check has a stated source and a numeric rule.
#pragma once

#include <string>
#include <vector>

namespace brisa::validation {

struct Check {
  std::string name;      ///< "<experiment>.<quantity>"
  std::string source;    ///< paper figure, issue rule or physics
  double value = 0.0;
  std::string unit;
  std::string expected;  ///< the rule as text, e.g. "[3, 4]", "< 60", "> heel_25kn"
  bool pass = false;
};

/// A number as the checks write it ("%g").
std::string format_value(double x);

Check in_range(std::string name, std::string source, double value, std::string unit, double lo, double hi);
Check at_most(std::string name, std::string source, double value, std::string unit, double hi);
Check at_least(std::string name, std::string source, double value, std::string unit, double lo);
/// A rule evaluated by the caller (e.g. "strictly increasing").
Check rule(std::string name, std::string source, double value, std::string unit, std::string expected, bool pass);

/// One line of a panel.
struct Series {
  std::string label;
  std::vector<double> x, y;
};

/// One plot: lines on common axes. kind: "line", "xy" (equal axes: a
/// trajectory), "polar" (x = angle [deg], y = radius), "scatter".
struct Panel {
  std::string title, x_label, y_label, kind = "line";
  std::vector<Series> series;
};

/// A scalar result worth reporting that is not a check (e.g. a VMG).
struct Value {
  std::string name;
  double value = 0.0;
  std::string unit;
};

struct Experiment {
  std::string id, title, figure;  ///< figure: the paper figure it reproduces, or the source
  std::string scenario;           ///< its scenario file
  std::vector<Check> checks;
  std::vector<Value> values;
  std::vector<Panel> panels;
  bool passed() const;
};

}  // namespace brisa::validation
