#include "core/devices/protocol/port_probe.h"

#include <cctype>
#include <span>

namespace slamr::probe {
namespace {

std::span<const std::uint8_t> asBytes(std::string_view text) {
  return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

std::string asString(const p2os::Bytes& bytes) { return {bytes.begin(), bytes.end()}; }

// QT first: a URG left streaming by a crashed client would bury the VV reply under scans. SCIP2.0 wakes
// old firmware that boots in SCIP 1.1 (a SCIP 2.0 sensor answers it with an error, harmlessly).
std::string laserQuery() { return scip2::commandLaserOff() + scip2::commandScip20() + scip2::commandVersion(); }

}  // namespace

PortProbe::PortProbe(ProbeOptions options) : m_options(std::move(options)) {}

std::optional<ProbeStep> PortProbe::nextStep() {
  if (m_found) m_stage = Stage::Done;
  switch (m_stage) {
    case Stage::Listen:
      if (!m_started) {
        m_started = true;
        m_baud_rate = m_options.listen_baud_rate;
        return ProbeStep{m_baud_rate, {}, m_options.listen_s};
      }
      m_stage = Stage::Laser;
      m_rate_index = 0;
      return nextStep();
    case Stage::Laser:
      if (auto step = laserStep()) return step;
      m_stage = Stage::BaseSync0;
      m_rate_index = 0;
      m_started = false;
      return nextStep();
    case Stage::BaseSync0:
    case Stage::BaseSync1:
    case Stage::BaseSync2: return baseStep();
    case Stage::Done: return std::nullopt;
  }
  return std::nullopt;
}

std::optional<ProbeStep> PortProbe::laserStep() {
  if (m_rate_index >= m_options.laser_baud_rates.size()) return std::nullopt;
  m_baud_rate = m_options.laser_baud_rates[m_rate_index++];
  m_scip.reset();  // what arrived at the previous rate is noise at this one
  m_answered = false;
  return ProbeStep{m_baud_rate, laserQuery(), m_options.laser_reply_s};
}

// SYNC0, SYNC1, SYNC2 at one rate, each only after the previous one was echoed; a missing echo moves on
// to the next rate from SYNC0 (which restarts the robot's handshake wherever it was).
std::optional<ProbeStep> PortProbe::baseStep() {
  const auto sync = [this](std::uint8_t number) {
    m_answered = false;
    return ProbeStep{m_baud_rate, asString(p2os::encodeCommand(number)), m_options.base_reply_s};
  };
  if (m_started && m_answered) {
    if (m_stage == Stage::BaseSync0) {
      m_stage = Stage::BaseSync1;
      return sync(p2os::command::kSync1);
    }
    if (m_stage == Stage::BaseSync1) {
      m_stage = Stage::BaseSync2;
      return sync(p2os::command::kSync2);
    }
  }
  if (m_rate_index >= m_options.base_baud_rates.size()) {
    m_stage = Stage::Done;
    return std::nullopt;
  }
  m_stage = Stage::BaseSync0;
  m_started = true;
  m_baud_rate = m_options.base_baud_rates[m_rate_index++];
  m_p2os.reset();
  return sync(p2os::command::kSync0);
}

bool PortProbe::feed(std::string_view bytes) {
  m_bytes_heard += bytes.size();
  // The reader may come into range at any step; at a rate other than its own its frames do not decode.
  for (const id12::TagFrame& frame : m_id12.feed(bytes)) {
    if (frame.ok && !m_found) m_found = Identification{DeviceKind::Rfid, "ID-12", {}, frame.tag_id, m_baud_rate};
  }
  if (m_found) return m_answered = true;
  switch (m_stage) {
    case Stage::Listen: return feedListen(bytes);
    case Stage::Laser: return feedLaser(bytes);
    case Stage::BaseSync0:
    case Stage::BaseSync1:
    case Stage::BaseSync2: return feedBase(bytes);
    case Stage::Done: return false;
  }
  return false;
}

// A Pioneer already open streams SIPs (10 Hz) without being asked: two of them say it is one.
bool PortProbe::feedListen(std::string_view bytes) {
  for (const p2os::Bytes& payload : m_p2os.feed(asBytes(bytes))) {
    if (p2os::classifyRobotPacket(payload) == p2os::RobotPacketType::StandardSip && ++m_sips_heard >= 2)
      m_found = Identification{DeviceKind::Base, {}, {}, {}, m_baud_rate};
  }
  return m_answered = m_found.has_value();
}

bool PortProbe::feedLaser(std::string_view bytes) {
  for (const scip2::Reply& reply : m_scip.feed(bytes)) {
    if (reply.command() != "VV") continue;
    if (auto version = scip2::parseVersion(reply)) {
      m_found = Identification{DeviceKind::Laser, laserModel(version->product), version->serial, {}, m_baud_rate};
    }
  }
  return m_answered = m_found.has_value();
}

bool PortProbe::feedBase(std::string_view bytes) {
  using T = p2os::RobotPacketType;
  for (const p2os::Bytes& payload : m_p2os.feed(asBytes(bytes))) {
    const T type = p2os::classifyRobotPacket(payload);
    if (type == T::Sync0 && m_stage == Stage::BaseSync0) m_answered = true;
    if (type == T::Sync1 && m_stage == Stage::BaseSync1) m_answered = true;
    if (type == T::Sync2 && m_stage == Stage::BaseSync2) {
      // Two echoes came before: it is a Pioneer even if the strings are missing.
      Identification base{DeviceKind::Base, {}, {}, {}, m_baud_rate};
      if (auto identity = p2os::decodeSync2Echo(payload)) {
        base.model = baseModel(identity->subclass);
        base.name = identity->name;
      }
      m_found = base;
      m_answered = true;
    }
  }
  return m_answered;
}

Verdict PortProbe::verdict() const {
  if (m_found) return Verdict::Identified;
  return m_bytes_heard == 0 ? Verdict::Silent : Verdict::Unrecognised;
}

std::string laserModel(std::string_view product) {
  for (std::size_t end = product.size(); end > 0;) {
    const std::size_t space = product.rfind(' ', end - 1);
    const std::size_t begin = space == std::string_view::npos ? 0 : space + 1;
    const std::string_view word = product.substr(begin, end - begin);
    if (word.find('-') != std::string_view::npos) return std::string(word);
    if (space == std::string_view::npos) break;
    end = space;
  }
  return std::string(product);
}

std::string baseModel(std::string_view subclass) {
  std::string base(subclass.substr(0, subclass.find('-')));  // "P3AT-SH": the -SH says which controller
  for (char& c : base) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const bool vendor_pattern = base.size() == 4 && base[0] == 'P' && std::isdigit(static_cast<unsigned char>(base[1]));
  if (!vendor_pattern) return std::string(subclass);
  return base.substr(0, 2) + "-" + base.substr(2);
}

}  // namespace slamr::probe
