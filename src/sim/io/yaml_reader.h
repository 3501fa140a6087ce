// Generic YAML reader for the file layer (sim/io only; yaml-cpp stays private
// to brisa_sim). YamlMap is a visitor over one YAML map that implements the
// v(key, field[, Rule]) protocol of the visit() functions in
// sim/model/params.h, and it collects every problem as a Diagnostic (file,
// line, dotted key path, value as written, rule) instead of stopping at the
// first one. Keys that are never read are reported as unknown, with the
// closest known key suggested.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/types.h"
#include "sim/model/params.h"

namespace brisa {

/// Problems found in one file, plus the line of every key read (so that
/// later checks such as compile_boat_model can point at a line too).
class YamlDiagnostics {
 public:
  explicit YamlDiagnostics(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }
  bool empty() const { return list_.empty(); }
  std::size_t size() const { return list_.size(); }
  void add(int line, std::string key, std::string value, std::string rule);
  void note_line(const std::string& path, int line) { lines_[path] = line; }
  /// Line of a key path, else of its closest recorded parent; 0 if none.
  int line_of(std::string path) const;
  /// Throws InputError with every diagnostic, in line order, if any.
  void throw_if_any();

 private:
  std::string file_;
  std::vector<Diagnostic> list_;
  std::map<std::string, int> lines_;
};

/// Reads a whole file; a missing or unreadable file becomes a diagnostic.
bool read_text_file(const std::string& path, std::string& text, YamlDiagnostics& d);
/// Parses YAML text; a syntax error becomes one diagnostic with its line.
bool parse_yaml(const std::string& text, YamlDiagnostics& d, YAML::Node& root);
/// The document must be a map of keys; otherwise adds a diagnostic.
bool check_root_map(const YAML::Node& root, YamlDiagnostics& d);

/// 1-based line of a node, or `fallback` when yaml-cpp has none.
int node_line(const YAML::Node& n, int fallback);
/// The value as written, for messages (flow style, shortened).
std::string written(const YAML::Node& n);
/// An unquoted scalar (quoted "12" is a string, not a number).
bool is_plain_scalar(const YAML::Node& n);
/// "must be > 0", "must be in [lo, hi]", ...; and the check itself.
std::string rule_text(const Rule& r);
bool satisfies(double x, const Rule& r);

// Readers of one value node; each adds a diagnostic and returns false on a problem.
bool read_value(YamlDiagnostics& d, const YAML::Node& n, const std::string& path, int line,
                std::string& out);
bool read_value(YamlDiagnostics& d, const YAML::Node& n, const std::string& path, int line,
                double& out, Rule rule = Rule::any());
bool read_value(YamlDiagnostics& d, const YAML::Node& n, const std::string& path, int line,
                int& out, Rule rule = Rule::any());
bool read_value(YamlDiagnostics& d, const YAML::Node& n, const std::string& path, int line,
                bool& out);
/// A sequence of exactly `count` numbers ("must be a list of 3 numbers").
bool read_numbers(YamlDiagnostics& d, const YAML::Node& n, const std::string& path, int line,
                  double* out, std::size_t count, Rule rule = Rule::any());
/// A sequence of any length of numbers.
bool read_number_list(YamlDiagnostics& d, const YAML::Node& n, const std::string& path, int line,
                      std::vector<double>& out, Rule rule = Rule::any());

class YamlMap;
template <class S>
concept YamlVisitable = requires(YamlMap& m, S& s) { visit(m, s); };

/// One YAML map being read. With `required`, every key read through
/// operator() must be present; otherwise absent keys keep the field's value.
class YamlMap {
 public:
  /// `node` should be a map; a null node reads as an empty map.
  YamlMap(YamlDiagnostics& d, const YAML::Node& node, std::string path, int line, bool required);

  // The visit() protocol: true when the key is present and its value valid
  // (the field is written only then).
  bool operator()(std::string_view key, std::string& out);
  bool operator()(std::string_view key, double& out, Rule rule = Rule::any());
  bool operator()(std::string_view key, int& out, Rule rule = Rule::any());
  bool operator()(std::string_view key, bool& out);
  bool operator()(std::string_view key, Vec3& out, Rule rule = Rule::any());
  bool operator()(std::string_view key, std::array<double, 6>& out, Rule rule = Rule::any());
  bool operator()(std::string_view key, std::vector<double>& out, Rule rule = Rule::any());
  template <YamlVisitable S>
  bool operator()(std::string_view key, S& out) {
    return map(key, [&](YamlMap& m) { visit(m, out); });
  }
  template <YamlVisitable S>
  bool operator()(std::string_view key, std::vector<S>& out) {
    out.clear();
    return list(key, [&](YamlMap& m, std::size_t) {
      S item{};
      visit(m, item);
      out.push_back(std::move(item));
    });
  }

  /// Like operator(), but the key must be present even in an optional map.
  template <class T, class... R>
  bool require(std::string_view key, T& out, R... rule) {
    const bool saved = required_;
    required_ = true;
    const bool ok = (*this)(key, out, rule...);
    required_ = saved;
    return ok;
  }

  /// Nested map at `key`: fn(child), then the child's unknown keys are
  /// checked. False when absent or not a map.
  bool map(std::string_view key, const std::function<void(YamlMap&)>& fn);
  /// List of maps at `key`: fn(item, index) for each item.
  bool list(std::string_view key, const std::function<void(YamlMap&, std::size_t)>& fn);

  // Lower level, for keys with rules of their own.
  bool has(std::string_view key);                  ///< present (also counts as a known key)
  const YAML::Node* take(std::string_view key);    ///< marks it read; nullptr if absent
  void skip_rest();                                ///< marks every key read (after an unsupported option)
  void reject_rest(const std::string& rule);       ///< every key not read yet is an error
  void error(std::string_view key, std::string rule);  ///< at the key's line, with its value
  void problem(std::string rule);                  ///< about this map as a whole
  std::string path(std::string_view key) const;   ///< dotted path of a key of this map
  const std::string& path() const { return path_; }
  int line(std::string_view key) const;            ///< the key's line, or the map's
  int line() const { return line_; }
  YamlDiagnostics& diagnostics() { return d_; }

  /// Reports unknown and missing keys; call once, after reading.
  void finish();

 private:
  struct Entry {
    std::string key;
    int line = 0;
    YAML::Node value;
    bool used = false;
  };
  Entry* find(std::string_view key);
  const Entry* find(std::string_view key) const;
  const Entry* fetch(std::string_view key);  // marks read; records missing when required
  void note_known(std::string_view key);

  YamlDiagnostics& d_;
  std::string path_;
  int line_ = 0;
  bool required_ = true;
  std::vector<Entry> entries_;
  std::vector<std::string> known_;
  std::vector<std::string> missing_;
};

/// A list of words, for keys that take one of several values.
using Words = std::initializer_list<std::string_view>;
std::string join_words(Words words, std::string_view sep);
std::string word_at(Words words, int i);
/// Index of the word at `key` in `words`; `fallback` when absent, -1 when
/// invalid (then a diagnostic "must be one of ..." was added).
int read_choice(YamlMap& m, std::string_view key, Words words, int fallback);
/// Degrees at `key` converted to radians; false when absent or invalid.
bool read_deg(YamlMap& m, std::string_view key, double& rad, Rule rule = Rule::any());

/// Closest candidate within edit distance 2 (for "did you mean"); "" if none.
std::string closest_key(std::string_view key, const std::vector<std::string>& candidates);

}  // namespace brisa
