// Wind CSV loader: Brisa's own columns, or an Iowa Environmental Mesonet
// (IEM) ASOS/METAR download, told apart by the header (a 'valid' column).
// Every problem found is collected and thrown in one InputError.
#include "sim/weather/wind_series_csv.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/units.h"
#include "sim/io/number_text.h"

namespace brisa {

namespace {

// A recorded speed is at most a scenario's mean wind (100 m/s, about 194 kn:
// sim/io/scenario.h), a time within 1e10 s of the record's zero.
constexpr double kMaxRecordSpeed_mps = 100.0, kMaxRecordSpeed_kn = 194.0, kMaxRecordTime_s = 1e10;

struct Row {
  int line = 0;  // 1-based line in the file
  std::vector<std::string> cells;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Comma-separated cells, trimmed; a double-quoted cell may hold commas.
std::vector<std::string> split_cells(std::string_view line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (const char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) cells.emplace_back();
    else cells.back().push_back(c);
  }
  for (auto& c : cells) c = std::string(trim(c));
  return cells;
}

// Non-blank lines that are not '#' comments.
std::vector<Row> read_rows(const std::string& text) {
  std::vector<Row> rows;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    rows.push_back({n, split_cells(t)});
  }
  return rows;
}

// Days since 1970-01-01 of a proleptic Gregorian date (days-from-civil).
std::int64_t days_from_civil(std::int64_t y, int m, int d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t yoe = y - era * 400;                              // [0, 399]
  const std::int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;  // [0, 365]
  const std::int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;      // [0, 146096]
  return era * 146097 + doe - 719468;
}

bool is_leap(std::int64_t y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

// "YYYY-MM-DD HH:MM" (or with 'T', optional ":SS"), UTC -> Unix seconds.
bool parse_utc(std::string_view s, std::int64_t& out) {
  const auto digits = [&](std::size_t at, std::size_t n, int& v) {
    if (at + n > s.size()) return false;
    v = 0;
    for (std::size_t i = at; i < at + n; ++i) {
      if (s[i] < '0' || s[i] > '9') return false;
      v = v * 10 + (s[i] - '0');
    }
    return true;
  };
  int y, mo, d, h, mi, sec = 0;
  if (!digits(0, 4, y) || s.size() < 16 || s[4] != '-' || !digits(5, 2, mo) || s[7] != '-' || !digits(8, 2, d) ||
      (s[10] != ' ' && s[10] != 'T') || !digits(11, 2, h) || s[13] != ':' || !digits(14, 2, mi))
    return false;
  if (s.size() != 16 && (s.size() != 19 || s[16] != ':' || !digits(17, 2, sec))) return false;
  static constexpr int kMonthDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (mo < 1 || mo > 12 || d < 1 || d > kMonthDays[mo - 1] + (mo == 2 && is_leap(y)) || h > 23 || mi > 59 || sec > 59)
    return false;
  out = days_from_civil(y, mo, d) * 86400 + h * 3600 + mi * 60 + sec;
  return true;
}

class Parser {
 public:
  Parser(const std::string& file, bool loop) : file_(file), loop_(loop) {}

  void parse_brisa(const std::vector<Row>& rows);
  void parse_metar(const std::vector<Row>& rows);
  WindSeries finish(int last_line, const char* no_rows_rule);

 private:
  void add(int line, std::string key, std::string value, std::string rule) {
    errors_.push_back({file_, line, std::move(key), std::move(value), std::move(rule)});
  }
  // The number in cell `col`, checked in [lo, hi]; false with a diagnostic.
  bool number(const Row& r, int col, const std::string& key, double& out, double lo, double hi);
  std::map<std::string, int> columns(const Row& header);
  bool same_width(const Row& r, const Row& header);

  std::string file_;
  bool loop_;
  std::vector<Diagnostic> errors_;
  std::vector<WindRecord> records_;
};

bool Parser::number(const Row& r, int col, const std::string& key, double& out, double lo, double hi) {
  const std::string& s = r.cells[col];
  if (parse_double(s, out) != NumberText::ok) {
    add(r.line, key, s, s.empty() ? "missing value" : "must be a finite number");
    return false;
  }
  if (out < lo || out > hi) {
    add(r.line, key, s, "must be in [" + format_number(lo) + ", " + format_number(hi) + "]");
    return false;
  }
  return true;
}

std::map<std::string, int> Parser::columns(const Row& header) {
  std::map<std::string, int> cols;
  for (int i = 0; i < static_cast<int>(header.cells.size()); ++i)
    if (!cols.emplace(header.cells[i], i).second) add(header.line, header.cells[i], "", "duplicate column");
  return cols;
}

bool Parser::same_width(const Row& r, const Row& header) {
  if (r.cells.size() == header.cells.size()) return true;
  add(r.line, "", "",
      "has " + std::to_string(r.cells.size()) + " cells, the header " + std::to_string(header.cells.size()));
  return false;
}

WindSeries Parser::finish(int last_line, const char* no_rows_rule) {
  if (records_.empty() && errors_.empty()) add(last_line, "", "", no_rows_rule);
  if (!errors_.empty()) throw InputError(std::move(errors_));
  WindSeries s;
  s.source = file_;
  s.records = std::move(records_);
  s.loop = loop_;
  s.period_s = loop_period_s(s.records);
  return s;
}

// ---- Brisa's columns --------------------------------------------------------

void Parser::parse_brisa(const std::vector<Row>& rows) {
  const Row& header = rows.front();
  const std::map<std::string, int> cols = columns(header);
  const auto col = [&](const char* name) { return cols.count(name) ? cols.at(name) : -1; };
  for (const auto& [name, i] : cols)
    if (name != "time_s" && name != "from_deg" && name != "speed_kn" && name != "speed_mps" && name != "gust_kn" &&
        name != "gust_mps")
      add(header.line, name, "",
          "unknown column; expected time_s, from_deg, speed_kn or speed_mps, gust_kn or gust_mps");
  if (col("speed_kn") >= 0 && col("speed_mps") >= 0)
    add(header.line, "speed_mps", "", "give one of speed_kn, speed_mps");
  if (col("gust_kn") >= 0 && col("gust_mps") >= 0) add(header.line, "gust_mps", "", "give one of gust_kn, gust_mps");
  const int c_t = col("time_s"), c_from = col("from_deg");
  const bool speed_kn = col("speed_kn") >= 0, gust_kn = col("gust_kn") >= 0;
  const int c_speed = speed_kn ? col("speed_kn") : col("speed_mps");
  const int c_gust = gust_kn ? col("gust_kn") : col("gust_mps");
  if (c_t < 0) add(header.line, "time_s", "", "missing column");
  if (c_from < 0) add(header.line, "from_deg", "", "missing column");
  if (c_speed < 0) add(header.line, "speed_kn", "", "missing column (or speed_mps)");
  if (c_t < 0 || c_from < 0 || c_speed < 0) return;
  const std::string speed_key = header.cells[c_speed];

  int prev_line = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const Row& r = rows[k];
    if (!same_width(r, header)) continue;
    double t = 0.0, from_deg = 0.0, speed = 0.0, gust = -1.0;
    bool ok = number(r, c_t, "time_s", t, -kMaxRecordTime_s, kMaxRecordTime_s);
    ok = number(r, c_from, "from_deg", from_deg, 0.0, 360.0) && ok;
    ok = number(r, c_speed, speed_key, speed, 0.0, speed_kn ? kMaxRecordSpeed_kn : kMaxRecordSpeed_mps) && ok;
    if (c_gust >= 0 && !r.cells[c_gust].empty())  // empty = not reported
      ok = number(r, c_gust, header.cells[c_gust], gust, 0.0, gust_kn ? kMaxRecordSpeed_kn : kMaxRecordSpeed_mps) && ok;
    if (!ok) continue;
    if (!records_.empty() && t <= records_.back().t_s) {
      add(r.line, "time_s", r.cells[c_t],
          "must be greater than the previous time_s (line " + std::to_string(prev_line) + ")");
      continue;
    }
    records_.push_back({t, wrap_2pi(deg2rad(from_deg)), speed_kn ? kn2mps(speed) : speed,
                        gust < 0.0 ? -1.0 : (gust_kn ? kn2mps(gust) : gust)});
    prev_line = r.line;
  }
}

// ---- IEM ASOS / METAR download ---------------------------------------------

bool missing(const std::string& s) { return s.empty() || s == "M" || s == "null"; }

void Parser::parse_metar(const std::vector<Row>& rows) {
  const Row& header = rows.front();
  const std::map<std::string, int> cols = columns(header);  // other columns are ignored
  const auto col = [&](const char* name) { return cols.count(name) ? cols.at(name) : -1; };
  const int c_station = col("station"), c_valid = col("valid"), c_drct = col("drct"), c_sknt = col("sknt"),
            c_gust = col("gust");
  for (const char* name : {"drct", "sknt"})
    if (col(name) < 0) add(header.line, name, "", "missing column (IEM ASOS download needs drct, sknt)");
  if (c_drct < 0 || c_sknt < 0) return;

  std::string station;
  std::int64_t t0 = 0, prev = 0;
  int prev_line = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const Row& r = rows[k];
    if (!same_width(r, header)) continue;
    if (c_station >= 0) {
      if (station.empty()) station = r.cells[c_station];
      else if (r.cells[c_station] != station)
        add(r.line, "station", r.cells[c_station], "one station per file (the first row has " + station + ")");
    }
    std::int64_t t = 0;
    if (!parse_utc(r.cells[c_valid], t)) {
      add(r.line, "valid", r.cells[c_valid], "must be a UTC time YYYY-MM-DD HH:MM");
      continue;
    }
    const std::string& drct = r.cells[c_drct];
    const std::string& sknt = r.cells[c_sknt];
    if (missing(drct) || drct == "VRB" || missing(sknt)) continue;  // no usable wind
    double from_deg = 0.0, speed_kn = 0.0, gust_kn = -1.0;
    bool ok = number(r, c_drct, "drct", from_deg, 0.0, 360.0);
    ok = number(r, c_sknt, "sknt", speed_kn, 0.0, kMaxRecordSpeed_kn) && ok;
    if (c_gust >= 0 && !missing(r.cells[c_gust])) ok = number(r, c_gust, "gust", gust_kn, 0.0, kMaxRecordSpeed_kn) && ok;
    if (!ok) continue;
    if (!records_.empty() && t <= prev) {
      if (t == prev) continue;  // a second report at the same minute: keep the first
      add(r.line, "valid", r.cells[c_valid],
          "must be later than the previous kept row (line " + std::to_string(prev_line) + ")");
      continue;
    }
    if (records_.empty()) t0 = t;
    records_.push_back({static_cast<double>(t - t0), wrap_2pi(deg2rad(from_deg)), kn2mps(speed_kn),
                        gust_kn < 0.0 ? -1.0 : kn2mps(gust_kn)});
    prev = t;
    prev_line = r.line;
  }
}

}  // namespace

WindSeries parse_wind_csv(const std::string& text, const std::string& file_name, bool loop) {
  const std::vector<Row> rows = read_rows(text);
  Parser p(file_name, loop);
  if (rows.empty()) return p.finish(0, "no header row and no wind rows");
  const Row& header = rows.front();
  bool metar = false;
  for (const auto& c : header.cells) metar = metar || c == "valid";
  if (metar) p.parse_metar(rows);
  else p.parse_brisa(rows);
  const int last = rows.back().line;
  return p.finish(last, metar ? "no usable rows (each has drct or sknt M, VRB or empty)" : "no wind rows");
}

WindSeries load_wind_csv(const std::string& path, bool loop) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError({{path, 0, "", "", "file not found"}});
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buf;
  buf << in.rdbuf();
  if (!in) throw InputError({{path, 0, "", "", "cannot read file"}});
  return parse_wind_csv(buf.str(), path, loop);
}

}  // namespace brisa
