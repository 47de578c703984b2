#include "core/devices/protocol/scip2_common.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>

namespace slamr::scip2 {

char checksum(std::string_view text) {
  unsigned sum = 0;
  for (const char c : text) sum += static_cast<unsigned char>(c);
  return static_cast<char>((sum & 0x3Fu) + 0x30u);
}

std::string withSum(std::string_view text) {
  std::string line(text);
  line.push_back(checksum(text));
  return line;
}

bool lineSumMatches(std::string_view line) {
  if (line.size() < 2) return false;
  const char sum = line.back();
  const std::string_view body = line.substr(0, line.size() - 1);
  if (checksum(body) == sum) return true;
  return body.back() == ';' && checksum(body.substr(0, body.size() - 1)) == sum;
}

std::string encodeValue(std::uint32_t value, int chars) {
  chars = std::clamp(chars, 1, 4);
  std::string out(static_cast<std::size_t>(chars), '0');
  for (int i = chars - 1; i >= 0; --i) {
    out[static_cast<std::size_t>(i)] = static_cast<char>((value & 0x3Fu) + 0x30u);
    value >>= 6;
  }
  return out;
}

std::optional<std::uint32_t> decodeValue(std::string_view chars) {
  if (chars.empty() || chars.size() > 4) return std::nullopt;
  std::uint32_t value = 0;
  for (const char c : chars) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x30 || u > 0x6F) return std::nullopt;
    value = (value << 6) | (u - 0x30u);
  }
  return value;
}

float rangeToMeters(std::uint32_t range_mm) {
  // 0 is LaserScan's "no return"; NaN would be a bad value that the estimator warns about.
  return isRangeError(range_mm) ? 0.0f : static_cast<float>(range_mm) * 0.001f;
}

std::string encodeRanges(std::span<const std::uint32_t> ranges_mm, int chars) {
  std::string data;
  data.reserve(ranges_mm.size() * static_cast<std::size_t>(chars));
  // Clamped, not masked: a too-long range must read as far, never wrap to a short one.
  const std::uint32_t max = (1u << (6 * std::clamp(chars, 1, 4))) - 1u;
  for (const std::uint32_t r : ranges_mm) data += encodeValue(std::min(r, max), chars);
  return data;
}

std::string splitDataLines(std::string_view data) {
  std::string out;
  for (std::size_t pos = 0; pos < data.size(); pos += kDataLineChars) {
    out += withSum(data.substr(pos, kDataLineChars));
    out.push_back('\n');
  }
  return out;
}

double SensorParameters::stepAngle_rad(double step) const {
  const int steps_per_turn = ares > 0 ? ares : 1024;
  return (step - afrt) * 2.0 * std::numbers::pi / steps_per_turn;
}

SensorParameters urg04lxParameters() {
  SensorParameters p;
  p.model = "URG-04LX(Hokuyo Automatic Co.,Ltd.)";
  return p;
}

std::string_view commandName(ScanCommand command) {
  switch (command) {
    case ScanCommand::GD: return "GD";
    case ScanCommand::GS: return "GS";
    case ScanCommand::MD: return "MD";
    case ScanCommand::MS: return "MS";
  }
  return "GD";
}

int ScanRequest::valueCount() const {
  const int steps = end_step - start_step + 1;
  if (steps <= 0) return 0;
  const int c = std::max(cluster, 1);
  return (steps + c - 1) / c;
}

namespace {

std::string digits(int value, int width) {
  int max = 1;
  for (int i = 0; i < width; ++i) max *= 10;
  value = std::clamp(value, 0, max - 1);
  std::string s = std::to_string(value);
  return std::string(static_cast<std::size_t>(width) - s.size(), '0') + s;
}

// Only plain decimal digits: from_chars alone would accept a leading '-'.
std::optional<int> parseDigits(std::string_view text) {
  if (text.empty() || !std::ranges::all_of(text, [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  int value = 0;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

std::optional<ScanCommand> scanCommandFromName(std::string_view name) {
  if (name == "GD") return ScanCommand::GD;
  if (name == "GS") return ScanCommand::GS;
  if (name == "MD") return ScanCommand::MD;
  if (name == "MS") return ScanCommand::MS;
  return std::nullopt;
}

}  // namespace

std::string scanEcho(const ScanRequest& request) {
  std::string text(commandName(request.command));
  // Appended one at a time: chained operator+ on temporaries trips a GCC 12 -Wrestrict false positive.
  text += digits(request.start_step, 4);
  text += digits(request.end_step, 4);
  text += digits(request.cluster, 2);
  if (isStreaming(request.command)) {
    text += digits(request.interval, 1);
    text += digits(request.count, 2);
  }
  return text;
}

std::expected<ScanRequest, std::string> parseScanRequest(std::string_view command) {
  const auto kind = scanCommandFromName(command.substr(0, 2));
  if (!kind) return std::unexpected(std::string("0E"));
  const std::size_t expected_length = isStreaming(*kind) ? 15 : 12;
  if (command.size() != expected_length) return std::unexpected(std::string("0C"));
  ScanRequest r;
  r.command = *kind;
  const auto start = parseDigits(command.substr(2, 4));
  if (!start) return std::unexpected(std::string("01"));
  const auto end = parseDigits(command.substr(6, 4));
  if (!end) return std::unexpected(std::string("02"));
  const auto cluster = parseDigits(command.substr(10, 2));
  if (!cluster) return std::unexpected(std::string("03"));
  r.start_step = *start;
  r.end_step = *end;
  r.cluster = *cluster;
  if (isStreaming(*kind)) {
    const auto interval = parseDigits(command.substr(12, 1));
    if (!interval) return std::unexpected(std::string("06"));
    const auto count = parseDigits(command.substr(13, 2));
    if (!count) return std::unexpected(std::string("07"));
    r.interval = *interval;
    r.count = *count;
  }
  return r;
}

std::string validateScanRange(const ScanRequest& request, const SensorParameters& params) {
  if (request.end_step > params.amax || request.start_step < params.amin) return "04";
  if (request.end_step < request.start_step) return "05";
  return "";
}

void LineSplitter::reset() {
  m_line.clear();
  m_after_cr = false;
  m_overlong = false;
  m_dropped = 0;
}

void LineSplitter::feed(std::string_view bytes, std::vector<Event>& out) {
  for (const char c : bytes) {
    const bool after_cr = m_after_cr;
    m_after_cr = (c == '\r');
    if (c == '\n' && after_cr) continue;  // the LF of a CRLF pair
    if (c == '\n' || c == '\r') {
      if (m_overlong) {
        out.push_back(Event{{}, true, m_dropped});
      } else {
        out.push_back(Event{std::move(m_line), false, 0});
      }
      m_line.clear();
      m_overlong = false;
      m_dropped = 0;
      continue;
    }
    if (m_overlong) {
      ++m_dropped;
    } else if (m_line.size() >= kMaxLineLength) {
      m_overlong = true;
      m_dropped = m_line.size() + 1;
      m_line.clear();
      m_line.shrink_to_fit();
    } else {
      m_line.push_back(c);
    }
  }
}

}  // namespace slamr::scip2
