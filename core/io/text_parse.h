#pragma once
// Strict number parsing for the text formats: a field is a number or the line is malformed
// (no silent zeros as atof gives, no NaN or infinity sneaking into the estimator).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace slamr {

// Splits on spaces, tabs and CR; never allocates the field text.
std::vector<std::string_view> splitFields(std::string_view line);

// The whole field must be a finite decimal number.
std::optional<double> parseFiniteDouble(std::string_view field);
std::optional<long long> parseInteger(std::string_view field);

// printf-style "%.Nf" without iostreams or locale surprises.
std::string formatFixed(double value, int decimals);
// "%.Nf" when that reads back as exactly `value`, else the shortest fixed-point text that does: a recorded log
// must give the estimator the very numbers the live run gave it (the same trajectory to the bit).
std::string formatExact(double value, int decimals);
std::string formatExact(float value, int decimals);

// "name:line" for messages.
std::string placeOf(const std::string& source, std::size_t line_number);

}  // namespace slamr
