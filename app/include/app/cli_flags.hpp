#pragma once
// CLI11 checks for numeric flags, one wording for all: the value must be a
// finite number (NaN and infinities refused) or a whole number, within a
// range that the message states, e.g.
//   error: --fps: must be a finite number in (0, 1000] (got nan)
//   error: --every: must be a whole number >= 1 (got 0)
// CLI11 runs a check on the text as given, before conversion, and prefixes
// the flag's name; main.cpp prints the line with "error: " and exits 2.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>

#include "core/result.hpp"

namespace ts::cli {

namespace detail {

inline std::string shortest(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

inline std::string got(const std::string& text) { return " (got " + (text.empty() ? "''" : text) + ")"; }

}  // namespace detail

// A finite number in (lo, hi] when `loOpen`, else in [lo, hi]; hi = +inf: no
// upper bound ("> lo" or ">= lo").
inline CLI::Validator finiteNumber(double lo, bool loOpen,
                                   double hi = std::numeric_limits<double>::infinity()) {
  const std::string range = std::isinf(hi) ? std::string(loOpen ? "> " : ">= ") + detail::shortest(lo)
                                           : "in " + std::string(loOpen ? "(" : "[") + detail::shortest(lo) +
                                                 ", " + detail::shortest(hi) + "]";
  return CLI::Validator(
      [lo, loOpen, hi, range](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        const bool parsed = !text.empty() && end == text.c_str() + text.size() && errno == 0;
        if (!parsed || !std::isfinite(v) || (loOpen ? v <= lo : v < lo) || v > hi)
          return "must be a finite number " + range + detail::got(text);
        return {};
      },
      range);
}

// A finite number > 0 (at most `hi`).
inline CLI::Validator positiveNumber(double hi = std::numeric_limits<double>::infinity()) {
  return finiteNumber(0.0, true, hi);
}

// A whole number in [lo, hi]; hi = the type's maximum: ">= lo".
inline CLI::Validator wholeNumber(long long lo, long long hi = std::numeric_limits<long long>::max()) {
  const std::string range = hi == std::numeric_limits<long long>::max()
                                ? ">= " + std::to_string(lo)
                                : "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        const bool parsed = !text.empty() && end == text.c_str() + text.size() && errno == 0;
        if (!parsed || v < lo || v > hi) return "must be a whole number " + range + detail::got(text);
        return {};
      },
      range);
}

// --size WxH of frames: sides 16-16384.
inline Status parseFrameSize(const std::string& text, int& w, int& h) {
  const auto x = text.find('x');
  auto whole = [](const std::string& s, int& v) {
    if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos) return false;
    v = std::stoi(s);
    return v >= 16 && v <= 16384;
  };
  if (x == std::string::npos || !whole(text.substr(0, x), w) || !whole(text.substr(x + 1), h))
    return makeError("--size: expected WxH with sides 16-16384, got '" + text + "'");
  return {};
}

}  // namespace ts::cli
