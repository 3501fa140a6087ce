#include "sim/io/yaml_writer.h"

#include "core/units.h"
#include "sim/io/number_text.h"

namespace brisa {

void emit_number(YAML::Emitter& out, std::string_view key, double x) {
  out << YAML::Key << std::string(key) << YAML::Value << format_number(x);
}

void emit_string(YAML::Emitter& out, std::string_view key, const std::string& s) {
  out << YAML::Key << std::string(key) << YAML::Value << YAML::DoubleQuoted << s;
}

void emit_numbers(YAML::Emitter& out, std::string_view key, const double* x, std::size_t n) {
  out << YAML::Key << std::string(key) << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (std::size_t i = 0; i < n; ++i) out << format_number(x[i]);
  out << YAML::EndSeq;
}

double degrees_of(double rad) {
  return shortest_preimage(rad, rad2deg(rad), [](double d) { return deg2rad(d); });
}

void YamlWriter::operator()(std::string_view key, int x, Rule) {
  out_ << YAML::Key << std::string(key) << YAML::Value << std::to_string(x);
}

void YamlWriter::operator()(std::string_view key, bool x) {
  out_ << YAML::Key << std::string(key) << YAML::Value << (x ? "true" : "false");
}

}  // namespace brisa
