#include "app/slamr/arg_list.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace slamr::cli {

std::optional<std::string> ArgList::value(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end()) return std::nullopt;
  return it->second;
}

Result<double> ArgList::number(const std::string& name, double fallback) const {
  const auto text = value(name);
  if (!text) return fallback;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), v);
  if (ec != std::errc() || end != text->data() + text->size() || !std::isfinite(v)) {
    return makeError(name + " expects a number, got '" + *text + "'");
  }
  return v;
}

namespace {

std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

template <typename T>
bool readWhole(const std::string& text, T& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

Result<double> ArgList::number(const std::string& name, double fallback, double min, double max,
                               const std::string& unit) const {
  auto v = number(name, fallback);
  if (!v) return v;
  if (*v < min || *v > max) {
    const std::string u = unit.empty() ? "" : " " + unit;
    return makeError(name + " must be between " + shortNumber(min) + " and " + shortNumber(max) + u + ", got " +
                     *value(name));
  }
  return v;
}

Result<long long> ArgList::integer(const std::string& name, long long fallback, long long min, long long max) const {
  const auto text = value(name);
  if (!text) return fallback;
  long long v = 0;
  if (!readWhole(*text, v)) return makeError(name + " expects a whole number, got '" + *text + "'");
  if (v < min || v > max)
    return makeError(name + " must be between " + std::to_string(min) + " and " + std::to_string(max) + ", got " +
                     *text);
  return v;
}

Result<std::uint64_t> ArgList::seed(const std::string& name, std::uint64_t fallback) const {
  const auto text = value(name);
  if (!text) return fallback;
  std::uint64_t v = 0;
  if (text->empty() || (*text)[0] == '-' || !readWhole(*text, v))
    return makeError(name + " expects a whole number from 0 to 18446744073709551615, got '" + *text + "'");
  return v;
}

Result<ArgList> parseArgs(const std::vector<std::string>& args, const ArgSpec& spec) {
  ArgList out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--") {  // the end of the options: the rest is positional, even when it starts with '-'
      out.positional.insert(out.positional.end(), args.begin() + static_cast<std::ptrdiff_t>(i) + 1, args.end());
      break;
    }
    if (a.size() < 2 || a[0] != '-') {
      out.positional.push_back(a);
      continue;
    }
    std::string name = a, inline_value;
    const auto eq = a.find('=');
    const bool has_inline = eq != std::string::npos;
    if (has_inline) {
      name = a.substr(0, eq);
      inline_value = a.substr(eq + 1);
    }
    if (spec.flags.count(name) && !has_inline) {
      out.flags.insert(name);
    } else if (spec.valued.count(name)) {
      if (has_inline) {
        out.values[name] = inline_value;
      } else if (i + 1 < args.size()) {
        out.values[name] = args[++i];
      } else {
        return makeError(name + " needs a value");
      }
    } else {
      return makeError("unknown option " + name);
    }
  }
  return out;
}

}  // namespace slamr::cli
