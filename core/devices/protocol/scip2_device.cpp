#include "core/devices/protocol/scip2_device.h"

#include <algorithm>
#include <charconv>
#include <optional>

namespace slamr::scip2 {

namespace {

std::optional<int> allDigits(std::string_view text) {
  if (text.empty() || !std::ranges::all_of(text, [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  int value = 0;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

bool isSupportedBitRate(int bps) {
  static constexpr int kRates[] = {19200, 38400, 57600, 115200, 250000, 500000, 750000};
  return std::ranges::find(kRates, bps) != std::end(kRates);
}

// "XX" plus a fixed number of digits, e.g. "SS115200"; returns the error status or "".
std::string parseNumeric(std::string_view body, std::size_t digits, int& value) {
  if (body.size() != 2 + digits) return "0C";
  const auto v = allDigits(body.substr(2));
  if (!v) return "0C";
  value = *v;
  return "";
}

void parseBody(std::string_view body, const SensorParameters& params, Command& c) {
  struct Simple {
    std::string_view name;
    CommandType type;
  };
  static constexpr Simple kSimple[] = {{"VV", CommandType::Version},  {"PP", CommandType::Parameters},
                                       {"II", CommandType::Status},   {"BM", CommandType::LaserOn},
                                       {"QT", CommandType::LaserOff}, {"RS", CommandType::Reset}};
  if (body == "SCIP2.0") {
    c.type = CommandType::Scip20;
    return;
  }
  const std::string_view name = body.substr(0, 2);
  for (const auto& s : kSimple) {
    if (name == s.name) {
      c.type = s.type;
      if (body.size() != 2) c.error = "0C";
      return;
    }
  }
  if (name == "GD" || name == "GS" || name == "MD" || name == "MS") {
    c.type = CommandType::Scan;
    const auto request = parseScanRequest(body);
    if (!request) {
      c.error = request.error();
      return;
    }
    c.scan = *request;
    c.error = validateScanRange(c.scan, params);
    return;
  }
  if (name == "SS") {
    c.type = CommandType::BitRate;
    c.error = parseNumeric(body, 6, c.bit_rate);
    if (c.ok() && !isSupportedBitRate(c.bit_rate)) c.error = "01";
    return;
  }
  if (name == "CR") {
    c.type = CommandType::MotorSpeed;
    c.error = parseNumeric(body, 2, c.motor_speed);
    if (c.ok() && c.motor_speed > 10 && c.motor_speed != 99) c.error = "01";
    return;
  }
  if (name == "TM") {
    c.type = CommandType::TimeSync;
    c.error = parseNumeric(body, 1, c.time_mode);
    if (c.ok() && c.time_mode > 2) c.error = "01";
    return;
  }
  c.type = CommandType::Unknown;
  c.error = "0E";
}

}  // namespace

Command parseCommandLine(std::string_view line, const SensorParameters& params) {
  Command c;
  c.echo = std::string(line);
  const auto semi = line.find(';');
  const std::string_view body = line.substr(0, semi);
  if (semi != std::string_view::npos) c.tag = std::string(line.substr(semi + 1));
  parseBody(body, params, c);
  // A tag the host could not read back in the echo (outside printable ASCII) is refused like an overlong
  // one, rather than echoed into a reply the host then drops (fuzz finding F1, docs/hardening.md).
  const bool printable = std::ranges::all_of(c.tag, [](char ch) { return ch >= 0x20 && ch < 0x7F; });
  if (c.ok() && (c.tag.size() > kMaxTagLength || !printable)) c.error = "0G";
  return c;
}

DeviceParser::DeviceParser(SensorParameters params) : m_params(std::move(params)) {}

std::vector<Command> DeviceParser::feed(std::string_view bytes) {
  std::vector<LineSplitter::Event> events;
  m_splitter.feed(bytes, events);
  std::vector<Command> out;
  for (auto& e : events) {
    if (e.overlong) {
      ++m_counters.overflows;
      m_counters.skipped_bytes += e.dropped + 1;
      continue;
    }
    if (e.line.empty()) continue;  // urg_library opens with a bare LF
    Command c = parseCommandLine(e.line, m_params);
    ++(c.ok() ? m_counters.good : m_counters.malformed);
    out.push_back(std::move(c));
  }
  return out;
}

// ---------------------------------------------------------------- replies

namespace {

std::string head(std::string_view echo, std::string_view status) {
  std::string out(echo);
  out.push_back('\n');
  out += status.size() == 1 ? std::string(status) : withSum(status);
  out.push_back('\n');
  return out;
}

// "KEY:value;" with the sum over the text before ';' (the SCIP 2.0 form, e.g. "DMIN:20;4").
std::string field(std::string_view key, std::string_view value) {
  std::string text = std::string(key) + ":" + std::string(value);
  return text + ";" + checksum(text) + "\n";
}

}  // namespace

std::string replyStatus(std::string_view echo, std::string_view status) {
  return head(echo, status) + "\n";
}

std::string replyVersion(std::string_view echo, const VersionInfo& info) {
  return head(echo, "00") + field("VEND", info.vendor) + field("PROD", info.product) +
         field("FIRM", info.firmware) + field("PROT", info.protocol) + field("SERI", info.serial) + "\n";
}

std::string replyParameters(std::string_view echo, const SensorParameters& p) {
  return head(echo, "00") + field("MODL", p.model) + field("DMIN", std::to_string(p.dmin_mm)) +
         field("DMAX", std::to_string(p.dmax_mm)) + field("ARES", std::to_string(p.ares)) +
         field("AMIN", std::to_string(p.amin)) + field("AMAX", std::to_string(p.amax)) +
         field("AFRT", std::to_string(p.afrt)) + field("SCAN", std::to_string(p.scan_rpm)) + "\n";
}

std::string replyStatusInfo(std::string_view echo, const StatusInfo& info) {
  return head(echo, "00") + field("MODL", info.model) + field("LASR", info.laser) +
         field("SCSP", info.scan_speed) + field("MESM", info.measure_mode) +
         field("SBPS", info.bit_rate) + field("TIME", info.time) + field("STAT", info.sensor_state) +
         "\n";
}

std::string replyTimestamp(std::string_view echo, std::uint32_t timestamp_ms) {
  return head(echo, "00") + withSum(encodeValue(timestamp_ms, 4)) + "\n\n";
}

std::string replyScan(std::string_view echo, std::string_view status, ScanCommand command,
                      std::uint32_t timestamp_ms, std::span<const std::uint32_t> ranges_mm) {
  return head(echo, status) + withSum(encodeValue(timestamp_ms, 4)) + "\n" +
         splitDataLines(encodeRanges(ranges_mm, charsPerValue(command))) + "\n";
}

std::string streamEcho(const Command& command, int remaining) {
  ScanRequest r = command.scan;
  r.count = std::clamp(remaining, 0, 99);
  std::string echo = scanEcho(r);
  if (command.echo.find(';') != std::string::npos) echo += ";" + command.tag;
  return echo;
}

}  // namespace slamr::scip2
