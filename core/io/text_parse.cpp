#include "core/io/text_parse.h"

#include <charconv>
#include <system_error>
#include <cmath>
#include <cstdio>

namespace slamr {

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

std::optional<double> parseFiniteDouble(std::string_view field) {
  if (field.empty()) return std::nullopt;
  // from_chars rejects a leading '+', which some writers emit.
  if (field.front() == '+') field.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || end != field.data() + field.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<long long> parseInteger(std::string_view field) {
  if (field.empty()) return std::nullopt;
  if (field.front() == '+') field.remove_prefix(1);
  long long value = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || end != field.data() + field.size()) return std::nullopt;
  return value;
}

std::string formatFixed(double value, int decimals) {
  char buffer[64];
  const int n = std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  if (n > 0 && static_cast<std::size_t>(n) < sizeof buffer) return std::string(buffer, static_cast<std::size_t>(n));
  // Only astronomically large values get here; fall back to exponent notation rather than truncate.
  std::snprintf(buffer, sizeof buffer, "%.*e", decimals, value);
  return buffer;
}

std::string placeOf(const std::string& source, std::size_t line_number) {
  return source + ":" + std::to_string(line_number);
}

namespace {

template <typename T>
std::string exactText(T value, int decimals) {
  std::string fixed = formatFixed(static_cast<double>(value), decimals);
  T back{};
  const auto [end, ec] = std::from_chars(fixed.data(), fixed.data() + fixed.size(), back);
  if (ec == std::errc() && end == fixed.data() + fixed.size() && back == value) return fixed;
  char buffer[512];
  const auto written = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed);
  if (written.ec != std::errc()) return fixed;
  return std::string(buffer, written.ptr);
}

}  // namespace

std::string formatExact(double value, int decimals) { return exactText(value, decimals); }
std::string formatExact(float value, int decimals) { return exactText(value, decimals); }

}  // namespace slamr
