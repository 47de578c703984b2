#include "core/io/carmen_types.h"

#include <array>
#include <cctype>
#include <fstream>
#include <vector>

#include "core/io/carmen_version.h"
#include "core/io/line_reader.h"
#include "core/io/text_parse.h"

namespace slamr {
namespace {

constexpr std::array<std::string_view, 32> kKnownSkipped = {
    "RLASER",     "TRUEPOS",     "SYNC",        "NMEA-GGA",     "NMEAGGA",     "NMEARMC",      "NMEAHDT",
    "RAWLASER1",  "RAWLASER2",   "RAWLASER3",   "RAWLASER4",    "ROBOTLASER0", "ROBOTLASER2",  "LASER3",
    "LASER4",     "REMISSIONFLASER", "REMISSIONRLASER", "SONAR", "BUMPER",     "SCANMARK",     "POSITIONLASER",
    "IMU",        "VECTORMOVE",  "ROBOTVELOCITY", "FOLLOWTRAJECTORY", "BASEVELOCITY", "ARMSTATE", "GPSNMEA",
    "ODOM_ACK",   "TRUEPOS_ACK", "ROBOTLASER_ACK", "KINECT"};

bool isMessageName(std::string_view name) {
  if (name.empty() || name.size() > 64 || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (!std::isalnum(u) && c != '_' && c != '-') return false;
  }
  return true;
}

// NUL, or more than 1 % control bytes in the first 64 KiB, means this is not a text log.
Result<void> checkText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError(path + ": cannot open for reading");
  std::vector<char> head(1 << 16);
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got == 0) return makeError(path + ": empty file, not a CARMEN log");
  std::size_t control = 0;
  for (std::size_t i = 0; i < got; ++i) {
    const auto c = static_cast<unsigned char>(head[i]);
    if (c == 0) return makeError(path + ": binary data (NUL byte at offset " + std::to_string(i) + "), not a CARMEN text log");
    if ((c < 0x20 && c != '\n' && c != '\r' && c != '\t') || c == 0x7f) ++control;
  }
  if (control * 100 > got) return makeError(path + ": binary data (" + std::to_string(control) + " control bytes in the first " +
                                            std::to_string(got) + "), not a CARMEN text log");
  return {};
}

// Our own logs say which format version wrote them; a newer one may mean lines this reader would misread,
// so it is refused rather than guessed at.
Result<void> refuseNewerVersion(const std::string& path, std::size_t line_number,
                                const std::vector<std::string_view>& fields) {
  if (fields.size() < 3 || fields[0] != "#" || fields[1] != kCarmenVersionTag) return {};
  const auto version = parseInteger(fields[2]);
  if (!version || *version <= kCarmenFormatVersion) return {};
  return makeError(placeOf(path, line_number) + ": written by a newer SLAM-R (log format version " +
                   std::to_string(*version) + "; this build reads up to " + std::to_string(kCarmenFormatVersion) +
                   "): not read, update SLAM-R");
}

}  // namespace

CarmenLineKind classifyCarmenType(std::string_view name) {
  if (name == "FLASER") return CarmenLineKind::Flaser;
  if (name == "ROBOTLASER1") return CarmenLineKind::RobotLaser;
  if (name == "ODOM") return CarmenLineKind::Odom;
  if (name == "PARAM") return CarmenLineKind::Param;
  if (name == "RFID") return CarmenLineKind::Rfid;
  for (const auto known : kKnownSkipped)
    if (name == known) return CarmenLineKind::KnownSkipped;
  return isMessageName(name) ? CarmenLineKind::Unknown : CarmenLineKind::NotAName;
}

Result<void> sniffCarmenFile(const std::string& path, std::size_t sniff_lines, std::size_t max_line_bytes) {
  if (auto text = checkText(path); !text) return text;
  auto lines = LineReader::open(path, max_line_bytes);
  if (!lines) return std::unexpected(lines.error());
  std::size_t looked = 0;
  while (looked < sniff_lines) {
    const auto line = lines->next();
    if (!line) break;
    const auto fields = splitFields(line->text);
    if (auto newer = refuseNewerVersion(path, line->number, fields); !newer) return newer;
    if (fields.empty() || fields[0].front() == '#') continue;
    ++looked;
    const auto kind = classifyCarmenType(fields[0]);
    if (kind != CarmenLineKind::Unknown && kind != CarmenLineKind::NotAName) return {};
  }
  if (looked == 0) return makeError(path + ": no data lines (only comments or blank lines), not a CARMEN log");
  return makeError(path + ": none of the first " + std::to_string(looked) +
                   " data lines is a CARMEN message (FLASER, ROBOTLASER1, ODOM, PARAM, ...), not a CARMEN log");
}

}  // namespace slamr
