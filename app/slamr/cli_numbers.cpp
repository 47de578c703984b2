#include "app/slamr/cli_numbers.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace slamr::cli {

namespace {

std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// The whole text as one number of type T, nothing left over (from_chars takes no sign '+', no hex prefix).
template <typename T>
bool readExactly(std::string_view text, T& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size();
}

std::string unitSuffix(const RealRange& range) { return range.unit.empty() ? "" : " " + std::string(range.unit); }

}  // namespace

Result<double> readReal(std::string_view flag, std::string_view text, const RealRange& range) {
  double v = 0.0;
  if (!readExactly(text, v) || !std::isfinite(v))
    return makeError(std::string(flag) + " expects a number, got '" + std::string(text) + "'");
  if (v < range.min || v > range.max)
    return makeError(std::string(flag) + " must be between " + shortNumber(range.min) + " and " +
                     shortNumber(range.max) + unitSuffix(range) + ", got " + std::string(text));
  return v;
}

Result<long long> readWhole(std::string_view flag, std::string_view text, long long min, long long max) {
  long long v = 0;
  if (!readExactly(text, v))
    return makeError(std::string(flag) + " expects a whole number, got '" + std::string(text) + "'");
  if (v < min || v > max)
    return makeError(std::string(flag) + " must be between " + std::to_string(min) + " and " + std::to_string(max) +
                     ", got " + std::string(text));
  return v;
}

Result<std::uint64_t> readSeed(std::string_view flag, std::string_view text) {
  std::uint64_t v = 0;
  if (text.starts_with('-') || !readExactly(text, v))
    return makeError(std::string(flag) + " expects a whole number from 0 to 18446744073709551615, got '" +
                     std::string(text) + "'");
  return v;
}

std::string realRangeText(const RealRange& range) {
  return shortNumber(range.min) + ".." + shortNumber(range.max) + unitSuffix(range);
}

}  // namespace slamr::cli
