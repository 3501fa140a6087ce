#include "sim/io/yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "core/units.h"
#include "sim/io/number_text.h"

namespace brisa {

// ---- diagnostics ----------------------------------------------------------

void YamlDiagnostics::add(int line, std::string key, std::string value, std::string rule) {
  list_.push_back({file_, line, std::move(key), std::move(value), std::move(rule)});
}

int YamlDiagnostics::line_of(std::string path) const {
  while (!path.empty()) {
    if (const auto it = lines_.find(path); it != lines_.end()) return it->second;
    const auto cut = path.find_last_of(".[");
    if (cut == std::string::npos) break;
    path.resize(cut);
  }
  return 0;
}

void YamlDiagnostics::throw_if_any() {
  if (list_.empty()) return;
  std::stable_sort(list_.begin(), list_.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
  throw InputError(list_);
}

// ---- files and documents --------------------------------------------------

bool read_text_file(const std::string& path, std::string& text, YamlDiagnostics& d) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    d.add(0, "", "", "file not found");
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buf;
  buf << in.rdbuf();
  if (!in) {
    d.add(0, "", "", "cannot read file");
    return false;
  }
  text = buf.str();
  return true;
}

bool parse_yaml(const std::string& text, YamlDiagnostics& d, YAML::Node& root) {
  try {
    const std::vector<YAML::Node> docs = YAML::LoadAll(text);  // all of them, so nothing is skipped unread
    for (std::size_t i = 1; i < docs.size(); ++i) {
      if (docs[i].IsNull()) continue;  // an empty one (a trailing `---`) holds nothing to miss
      d.add(node_line(docs[i], 0), "", "",
            "a second YAML document (after `---` or `...`): a Brisa file holds one; remove it or move it to its "
            "own file");
      return false;
    }
    root = docs.empty() ? YAML::Node() : docs.front();
    return true;
  } catch (const YAML::ParserException& e) {
    d.add(e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "", "invalid YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    d.add(0, "", "", std::string("invalid YAML: ") + e.what());
  }
  return false;
}

bool check_root_map(const YAML::Node& root, YamlDiagnostics& d) {
  if (root.IsMap()) return true;
  if (root.IsNull())
    d.add(0, "", "", "the file is empty (expected `key: value` lines)");
  else
    d.add(node_line(root, 1), "", written(root), "the file must be a map of `key: value` lines");
  return false;
}

// ---- single values --------------------------------------------------------

int node_line(const YAML::Node& n, int fallback) {
  const int line = n.Mark().line;
  return line >= 0 ? line + 1 : fallback;
}

std::string written(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "";
  std::string s;
  if (n.IsScalar()) {
    s = is_plain_scalar(n) ? n.Scalar() : "\"" + n.Scalar() + "\"";
  } else {
    YAML::Emitter e;
    e.SetSeqFormat(YAML::Flow);
    e.SetMapFormat(YAML::Flow);
    e << n;
    s = e.good() ? e.c_str() : "?";
  }
  if (const auto nl = s.find('\n'); nl != std::string::npos) s = s.substr(0, nl) + " ...";
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

// Quoted ("!") and !!str-tagged scalars are strings, never numbers or booleans.
bool is_plain_scalar(const YAML::Node& n) {
  return n.IsScalar() && n.Tag() != "!" && n.Tag() != "tag:yaml.org,2002:str";
}

std::string rule_text(const Rule& r) {
  switch (r.kind) {
    case Rule::Kind::positive: return "must be > 0";
    case Rule::Kind::nonnegative: return "must be >= 0";
    case Rule::Kind::range:
      if (std::isinf(r.lo)) return "must be <= " + format_number(r.hi);
      if (std::isinf(r.hi)) return "must be >= " + format_number(r.lo);
      return "must be in [" + format_number(r.lo) + ", " + format_number(r.hi) + "]";
    case Rule::Kind::integer_range:
      return "must be an integer in [" + format_number(r.lo) + ", " + format_number(r.hi) + "]";
    case Rule::Kind::any: break;
  }
  return "";
}

bool satisfies(double x, const Rule& r) {
  switch (r.kind) {
    case Rule::Kind::positive: return x > 0.0;
    case Rule::Kind::nonnegative: return x >= 0.0;
    case Rule::Kind::range: return x >= r.lo && x <= r.hi;
    case Rule::Kind::integer_range: return x >= r.lo && x <= r.hi && x == std::floor(x);
    case Rule::Kind::any: break;
  }
  return true;
}

bool read_value(YamlDiagnostics& d, const YAML::Node& n, const std::string& path, int line,
                std::string& out) {
  if (!n.IsScalar()) {
    d.add(line, path, written(n), "must be a string");
    return false;
  }
  out = n.Scalar();
  return true;
}

bool read_value(YamlDiagnostics& d, const YAML::Node& n, const std::string& path, int line,
                double& out, Rule rule) {
  double v = 0.0;
  const NumberText t = is_plain_scalar(n) ? parse_double(n.Scalar(), v) : NumberText::not_a_number;
  if (t != NumberText::ok) {
    d.add(line, path, written(n),
          t == NumberText::not_a_number ? "must be a number" : "must be a finite number");
    return false;
  }
  if (!satisfies(v, rule)) {
    d.add(line, path, written(n), rule_text(rule));
    return false;
  }
  out = v;
  return true;
}

bool read_value(YamlDiagnostics& d, const YAML::Node& n, const std::string& path, int line,
                int& out, Rule rule) {
  std::int64_t v = 0;
  const NumberText t = is_plain_scalar(n) ? parse_int64(n.Scalar(), v) : NumberText::not_a_number;
  const bool fits = t == NumberText::ok && v >= std::numeric_limits<int>::min() &&
                    v <= std::numeric_limits<int>::max();
  if (t == NumberText::not_a_number) {
    d.add(line, path, written(n), "must be an integer");
    return false;
  }
  if (!fits || !satisfies(static_cast<double>(v), rule)) {
    const std::string r = rule_text(rule);
    d.add(line, path, written(n), r.empty() ? "integer out of range" : r);
    return false;
  }
  out = static_cast<int>(v);
  return true;
}

bool read_value(YamlDiagnostics& d, const YAML::Node& n, const std::string& path, int line,
                bool& out) {
  const std::string s = is_plain_scalar(n) ? n.Scalar() : "";
  if (s == "true" || s == "True" || s == "TRUE") {
    out = true;
  } else if (s == "false" || s == "False" || s == "FALSE") {
    out = false;
  } else {
    d.add(line, path, written(n), "must be true or false");
    return false;
  }
  return true;
}

std::string join_words(Words words, std::string_view sep) {
  std::string s;
  for (const auto w : words) {
    if (!s.empty()) s.append(sep);
    s.append(w);
  }
  return s;
}

std::string word_at(Words words, int i) { return std::string(*(words.begin() + i)); }

int read_choice(YamlMap& m, std::string_view key, Words words, int fallback) {
  if (!m.has(key)) return fallback;
  std::string word;
  if (!m(key, word)) return -1;
  int i = 0;
  for (const auto w : words) {
    if (w == word) return i;
    ++i;
  }
  m.error(key, "must be one of " + join_words(words, ", "));
  return -1;
}

bool read_deg(YamlMap& m, std::string_view key, double& rad, Rule rule) {
  double deg = 0.0;
  if (!m(key, deg, rule)) return false;
  rad = deg2rad(deg);
  return true;
}

namespace {

// One list item: 0 ok, 1 not a number, 2 not finite, 3 rule violated.
int read_item(const YAML::Node& item, double& out, Rule rule) {
  double v = 0.0;
  const NumberText t = is_plain_scalar(item) ? parse_double(item.Scalar(), v) : NumberText::not_a_number;
  if (t == NumberText::not_a_number) return 1;
  if (t != NumberText::ok) return 2;
  if (!satisfies(v, rule)) return 3;
  out = v;
  return 0;
}

std::string item_path(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// Reads every item of a sequence; false (with diagnostics) on any bad item.
bool read_items(YamlDiagnostics& d, const YAML::Node& n, const std::string& path, int line,
                std::vector<double>& out, Rule rule, const std::string& shape) {
  bool ok = true;
  std::size_t i = 0;
  for (const auto& item : n) {
    double v = 0.0;
    const int r = read_item(item, v, rule);
    if (r == 1) {
      d.add(line, path, written(n), shape);
      return false;
    }
    if (r != 0) {
      d.add(node_line(item, line), item_path(path, i), written(item),
            r == 2 ? "must be a finite number" : rule_text(rule));
      ok = false;
    }
    out.push_back(v);
    ++i;
  }
  return ok;
}

}  // namespace

bool read_numbers(YamlDiagnostics& d, const YAML::Node& n, const std::string& path, int line,
                  double* out, std::size_t count, Rule rule) {
  const std::string shape = "must be a list of " + std::to_string(count) + " numbers";
  if (!n.IsSequence() || n.size() != count) {
    d.add(line, path, written(n), shape);
    return false;
  }
  std::vector<double> v;
  if (!read_items(d, n, path, line, v, rule, shape)) return false;
  std::copy(v.begin(), v.end(), out);
  return true;
}

bool read_number_list(YamlDiagnostics& d, const YAML::Node& n, const std::string& path, int line,
                      std::vector<double>& out, Rule rule) {
  const std::string shape = "must be a list of numbers";
  if (!n.IsSequence()) {
    d.add(line, path, written(n), shape);
    return false;
  }
  std::vector<double> v;
  if (!read_items(d, n, path, line, v, rule, shape)) return false;
  out = std::move(v);
  return true;
}

// ---- maps -----------------------------------------------------------------

YamlMap::YamlMap(YamlDiagnostics& d, const YAML::Node& node, std::string path, int line, bool required)
    : d_(d), path_(std::move(path)), line_(line), required_(required) {
  if (!node.IsMap()) return;
  for (const auto& kv : node) {
    Entry e;
    e.key = kv.first.IsScalar() ? kv.first.Scalar() : written(kv.first);
    e.line = node_line(kv.first, line);
    e.value = kv.second;
    if (find(e.key)) {
      d_.add(e.line, this->path(e.key), written(e.value), "duplicate key");
      e.used = true;
    }
    entries_.push_back(std::move(e));
  }
}

YamlMap::Entry* YamlMap::find(std::string_view key) {
  for (auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

const YamlMap::Entry* YamlMap::find(std::string_view key) const {
  for (const auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

void YamlMap::note_known(std::string_view key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
}

const YamlMap::Entry* YamlMap::fetch(std::string_view key) {
  note_known(key);
  Entry* e = find(key);
  if (!e) {
    if (required_ && std::find(missing_.begin(), missing_.end(), key) == missing_.end())
      missing_.emplace_back(key);
    return nullptr;
  }
  e->used = true;
  d_.note_line(path(key), e->line);
  return e;
}

std::string YamlMap::path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

int YamlMap::line(std::string_view key) const {
  const Entry* e = find(key);
  return e ? e->line : line_;
}

bool YamlMap::operator()(std::string_view key, std::string& out) {
  const Entry* e = fetch(key);
  return e && read_value(d_, e->value, path(key), e->line, out);
}

bool YamlMap::operator()(std::string_view key, double& out, Rule rule) {
  const Entry* e = fetch(key);
  return e && read_value(d_, e->value, path(key), e->line, out, rule);
}

bool YamlMap::operator()(std::string_view key, int& out, Rule rule) {
  const Entry* e = fetch(key);
  return e && read_value(d_, e->value, path(key), e->line, out, rule);
}

bool YamlMap::operator()(std::string_view key, bool& out) {
  const Entry* e = fetch(key);
  return e && read_value(d_, e->value, path(key), e->line, out);
}

bool YamlMap::operator()(std::string_view key, Vec3& out, Rule rule) {
  const Entry* e = fetch(key);
  double v[3];
  if (!e || !read_numbers(d_, e->value, path(key), e->line, v, 3, rule)) return false;
  out = Vec3(v[0], v[1], v[2]);
  return true;
}

bool YamlMap::operator()(std::string_view key, std::array<double, 6>& out, Rule rule) {
  const Entry* e = fetch(key);
  return e && read_numbers(d_, e->value, path(key), e->line, out.data(), out.size(), rule);
}

bool YamlMap::operator()(std::string_view key, std::vector<double>& out, Rule rule) {
  const Entry* e = fetch(key);
  return e && read_number_list(d_, e->value, path(key), e->line, out, rule);
}

bool YamlMap::map(std::string_view key, const std::function<void(YamlMap&)>& fn) {
  const Entry* e = fetch(key);
  if (!e) return false;
  if (!e->value.IsMap() && !(e->value.IsNull() && !required_)) {
    d_.add(e->line, path(key), written(e->value), "must be a map of keys");
    return false;
  }
  YamlMap child(d_, e->value, path(key), e->line, required_);
  fn(child);
  child.finish();
  return true;
}

bool YamlMap::list(std::string_view key, const std::function<void(YamlMap&, std::size_t)>& fn) {
  const Entry* e = fetch(key);
  if (!e) return false;
  if (e->value.IsNull() && !required_) return true;
  if (!e->value.IsSequence()) {
    d_.add(e->line, path(key), written(e->value), "must be a list");
    return false;
  }
  std::size_t i = 0;
  for (const auto& item : e->value) {
    const std::string p = item_path(path(key), i);
    const int line = node_line(item, e->line);
    if (!item.IsMap()) {
      d_.add(line, p, written(item), "must be a map of keys");
    } else {
      YamlMap child(d_, item, p, line, required_);
      fn(child, i);
      child.finish();
    }
    ++i;
  }
  return true;
}

bool YamlMap::has(std::string_view key) {
  note_known(key);
  return find(key) != nullptr;
}

const YAML::Node* YamlMap::take(std::string_view key) {
  note_known(key);
  Entry* e = find(key);
  if (!e) return nullptr;
  e->used = true;
  d_.note_line(path(key), e->line);
  return &e->value;
}

void YamlMap::skip_rest() {
  for (auto& e : entries_) e.used = true;
}

void YamlMap::reject_rest(const std::string& rule) {
  for (auto& e : entries_)
    if (!e.used) {
      d_.add(e.line, path(e.key), written(e.value), rule);
      e.used = true;
    }
}

void YamlMap::error(std::string_view key, std::string rule) {
  const Entry* e = find(key);
  d_.add(e ? e->line : line_, path(key), e ? written(e->value) : "", std::move(rule));
}

void YamlMap::problem(std::string rule) { d_.add(line_, path_, "", std::move(rule)); }

void YamlMap::finish() {
  // suggest only known keys that are absent: a present one is no typo target
  std::vector<std::string> absent;
  for (const auto& k : known_)
    if (!find(k)) absent.push_back(k);
  std::vector<std::string> suggested;
  for (auto& e : entries_) {
    if (e.used) continue;
    std::string rule = "unknown key";
    if (const std::string s = closest_key(e.key, absent); !s.empty()) {
      rule += "; did you mean '" + s + "'?";
      suggested.push_back(s);
    }
    d_.add(e.line, path(e.key), written(e.value), rule);
    e.used = true;
  }
  // a missing key already suggested for a typo is not reported twice
  for (const auto& k : missing_)
    if (std::find(suggested.begin(), suggested.end(), k) == suggested.end())
      d_.add(line_, path(k), "", "missing required key");
  missing_.clear();
}

std::string closest_key(std::string_view key, const std::vector<std::string>& candidates) {
  // optimal string alignment distance (a transposition counts as one edit)
  auto distance = [](std::string_view a, std::string_view b) {
    std::vector<std::vector<std::size_t>> t(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) t[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) t[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
        t[i][j] = std::min({t[i - 1][j] + 1, t[i][j - 1] + 1, t[i - 1][j - 1] + cost});
        if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
          t[i][j] = std::min(t[i][j], t[i - 2][j - 2] + 1);
      }
    return t[a.size()][b.size()];
  };
  std::string best;
  std::size_t best_d = 3;
  for (const auto& c : candidates) {
    const std::size_t dist = distance(key, c);
    if (dist < best_d) {
      best_d = dist;
      best = c;
    }
  }
  return best;
}

}  // namespace brisa
