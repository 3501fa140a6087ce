// Strict text <-> number conversions for the file layer (sim/io): what the
// YAML reader accepts as a number, and the shortest text that reads back to
// the same double (used by the writers and in error messages).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace brisa {

enum class NumberText { ok, not_a_number, not_finite, out_of_range };

/// Decimal or scientific notation, optional sign; YAML's .inf / .nan and
/// overflow give not_finite. The whole text must be consumed.
NumberText parse_double(std::string_view text, double& out);

/// Decimal integer with optional sign; out_of_range when it does not fit.
NumberText parse_int64(std::string_view text, std::int64_t& out);
NumberText parse_uint64(std::string_view text, std::uint64_t& out);

/// Shortest decimal text that parses back to exactly `x` ("0.1", "120").
std::string format_number(double x);

/// A value d with f(d) == y exactly, written with as few digits as possible
/// (e.g. degrees that convert back to the same radians); falls back to `guess`.
double shortest_preimage(double y, double guess, double (*f)(double));

}  // namespace brisa
