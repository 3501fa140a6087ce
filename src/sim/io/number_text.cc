#include "sim/io/number_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <locale.h>
#include <string>

namespace brisa {

namespace {

// from_chars rejects a leading '+'; YAML allows it.
std::string_view strip_plus(std::string_view s) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  return s;
}

bool is_yaml_special(std::string_view s) {
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.remove_prefix(1);
  return s == ".inf" || s == ".Inf" || s == ".INF" || s == ".nan" || s == ".NaN" || s == ".NAN";
}

template <class T>
NumberText parse_integer(std::string_view text, T& out) {
  const std::string_view s = strip_plus(text);
  if (s.empty()) return NumberText::not_a_number;
  T v{};
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range) return NumberText::out_of_range;
  if (ec != std::errc() || ptr != s.data() + s.size()) return NumberText::not_a_number;
  out = v;
  return NumberText::ok;
}

}  // namespace

NumberText parse_double(std::string_view text, double& out) {
  if (is_yaml_special(text)) return NumberText::not_finite;
  const std::string_view s = strip_plus(text);
  if (s.empty()) return NumberText::not_a_number;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ptr != s.data() + s.size()) return NumberText::not_a_number;
  if (ec == std::errc::result_out_of_range) {  // past the doubles: overflow is not finite, underflow is ~0
    static const locale_t c_locale = ::newlocale(LC_ALL_MASK, "C", nullptr);  // a '.' whatever the process locale
    const double r = ::strtod_l(std::string(s).c_str(), nullptr, c_locale);
    if (!std::isfinite(r)) return NumberText::not_finite;
    out = r;
    return NumberText::ok;
  }
  if (ec != std::errc()) return NumberText::not_a_number;
  if (!std::isfinite(v)) return NumberText::not_finite;  // "inf", "nan"
  out = v;
  return NumberText::ok;
}

NumberText parse_int64(std::string_view text, std::int64_t& out) { return parse_integer(text, out); }

NumberText parse_uint64(std::string_view text, std::uint64_t& out) {
  if (!text.empty() && text[0] == '-') return NumberText::out_of_range;
  return parse_integer(text, out);
}

std::string format_number(double x) {
  if (x == 0.0) return std::signbit(x) ? "-0" : "0";
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, x);
  if (ec != std::errc()) return "nan";
  return std::string(buf, ptr);
}

double shortest_preimage(double y, double guess, double (*f)(double)) {
  // fewest significant digits first: finds the value the user wrote
  for (int digits = 1; digits <= 17; ++digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, guess);
    double d = 0.0;
    if (parse_double(buf, d) == NumberText::ok && f(d) == y) return d;
  }
  // then neighbours of the guess, a few ulps away
  double up = guess, down = guess;
  for (int i = 0; i < 16; ++i) {
    up = std::nextafter(up, std::numeric_limits<double>::infinity());
    if (f(up) == y) return up;
    down = std::nextafter(down, -std::numeric_limits<double>::infinity());
    if (f(down) == y) return down;
  }
  return guess;
}

}  // namespace brisa
