// YAML writing helpers for sim/io: YamlWriter is the inverse of YamlMap, a
// visitor that writes a visit()-able struct as a block map; numbers are
// written in the shortest text that reads back to the same double.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.h"
#include "sim/model/params.h"

namespace brisa {

/// Writes `key: number` (shortest round-trip text).
void emit_number(YAML::Emitter& out, std::string_view key, double x);
/// Writes `key: "text"` (always quoted, so that "null" or "12" stay strings).
void emit_string(YAML::Emitter& out, std::string_view key, const std::string& s);
/// Writes `key: [a, b, ...]` in flow style.
void emit_numbers(YAML::Emitter& out, std::string_view key, const double* x, std::size_t n);

/// Degrees d that convert back exactly: deg2rad(d) == rad, with few digits.
double degrees_of(double rad);

class YamlWriter;
template <class S>
concept YamlWritable = requires(YamlWriter& w, S& s) { visit(w, s); };

/// Visitor that writes every key of a struct (the Rule arguments are ignored).
class YamlWriter {
 public:
  explicit YamlWriter(YAML::Emitter& out) : out_(out) {}

  void operator()(std::string_view key, const std::string& s) { emit_string(out_, key, s); }
  void operator()(std::string_view key, double x, Rule = Rule::any()) { emit_number(out_, key, x); }
  void operator()(std::string_view key, int x, Rule = Rule::any());
  void operator()(std::string_view key, bool x);
  void operator()(std::string_view key, const Vec3& x, Rule = Rule::any()) {
    emit_numbers(out_, key, x.data(), 3);
  }
  void operator()(std::string_view key, const std::array<double, 6>& x, Rule = Rule::any()) {
    emit_numbers(out_, key, x.data(), x.size());
  }
  void operator()(std::string_view key, const std::vector<double>& x, Rule = Rule::any()) {
    emit_numbers(out_, key, x.data(), x.size());
  }
  template <YamlWritable S>
  void operator()(std::string_view key, S& s) {
    out_ << YAML::Key << std::string(key) << YAML::Value << YAML::BeginMap;
    visit(*this, s);
    out_ << YAML::EndMap;
  }
  template <YamlWritable S>
  void operator()(std::string_view key, std::vector<S>& items) {
    out_ << YAML::Key << std::string(key) << YAML::Value << YAML::BeginSeq;
    for (auto& s : items) {
      out_ << YAML::BeginMap;
      visit(*this, s);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }

 private:
  YAML::Emitter& out_;
};

}  // namespace brisa
