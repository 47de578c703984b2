#include "core/devices/protocol/p2os.h"

#include <algorithm>
#include <cmath>

namespace slamr::p2os {

// ---------------------------------------------------------------- framing

std::uint16_t checksum(std::span<const std::uint8_t> payload) {
  std::uint32_t c = 0;
  std::size_t i = 0;
  for (; i + 1 < payload.size(); i += 2) {
    c = (c + ((static_cast<std::uint32_t>(payload[i]) << 8) | payload[i + 1])) & 0xFFFFu;
  }
  if (i < payload.size()) c ^= payload[i];
  return static_cast<std::uint16_t>(c);
}

Result<Bytes> framePacket(std::span<const std::uint8_t> payload) {
  if (payload.empty() || payload.size() > kMaxPayload) {
    return makeError("P2OS payload must be 1.." + std::to_string(kMaxPayload) + " bytes, got " +
                     std::to_string(payload.size()));
  }
  Bytes packet{kHeader0, kHeader1, static_cast<std::uint8_t>(payload.size() + 2)};
  packet.insert(packet.end(), payload.begin(), payload.end());
  const std::uint16_t sum = checksum(payload);
  packet.push_back(static_cast<std::uint8_t>(sum >> 8));
  packet.push_back(static_cast<std::uint8_t>(sum & 0xFF));
  return packet;
}

std::vector<Bytes> PacketDecoder::feed(std::span<const std::uint8_t> bytes) {
  std::vector<Bytes> out;
  // Chunks keep the buffer at one packet plus a chunk however much is fed at once.
  constexpr std::size_t kChunk = 512;
  for (std::size_t pos = 0; pos < bytes.size(); pos += kChunk) {
    const auto chunk = bytes.subspan(pos, std::min(kChunk, bytes.size() - pos));
    m_buffer.insert(m_buffer.end(), chunk.begin(), chunk.end());
    scan(out);
  }
  return out;
}

void PacketDecoder::scan(std::vector<Bytes>& out) {
  std::size_t pos = 0;
  const std::size_t n = m_buffer.size();
  while (pos < n) {
    if (m_buffer[pos] != kHeader0 || (pos + 1 < n && m_buffer[pos + 1] != kHeader1)) {
      ++m_counters.skipped_bytes;
      ++pos;
      continue;
    }
    if (pos + 3 > n) break;  // header (or its first byte) at the end: wait for more
    const std::size_t count = m_buffer[pos + 2];
    if (count < 3 || count > kMaxCount) {
      ++m_counters.malformed;
      ++m_counters.skipped_bytes;
      ++pos;
      continue;
    }
    if (pos + 3 + count > n) break;
    const auto payload = std::span(m_buffer).subspan(pos + 3, count - 2);
    const std::uint16_t sum = static_cast<std::uint16_t>((m_buffer[pos + 3 + count - 2] << 8) |
                                                         m_buffer[pos + 3 + count - 1]);
    if (checksum(payload) != sum) {
      ++m_counters.bad_checksum;
      ++m_counters.skipped_bytes;
      ++pos;  // the count may be what was corrupted: look for a packet inside this one
      continue;
    }
    out.emplace_back(payload.begin(), payload.end());
    ++m_counters.good;
    pos += 3 + count;
  }
  m_buffer.erase(m_buffer.begin(), m_buffer.begin() + static_cast<std::ptrdiff_t>(pos));
}

// ---------------------------------------------------------------- little-endian helpers

namespace {

void putU16(Bytes& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v & 0xFF));
  b.push_back(static_cast<std::uint8_t>(v >> 8));
}
void putI16(Bytes& b, std::int16_t v) { putU16(b, static_cast<std::uint16_t>(v)); }

// Reads little-endian fields in order; once a read runs past the end, `ok` stays false.
class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> data) : m_data(data) {}
  bool has(std::size_t n) const { return m_pos + n <= m_data.size(); }
  std::uint8_t u8() { return has(1) ? m_data[m_pos++] : fail(1); }
  std::uint16_t u16() {
    if (!has(2)) return fail(2);
    const auto v = static_cast<std::uint16_t>(m_data[m_pos] | (m_data[m_pos + 1] << 8));
    m_pos += 2;
    return v;
  }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  bool ok() const { return m_ok; }
  std::size_t remaining() const { return m_data.size() - m_pos; }
  std::size_t position() const { return m_pos; }

 private:
  std::uint8_t fail(std::size_t) {
    m_ok = false;
    m_pos = m_data.size();
    return 0;
  }
  std::span<const std::uint8_t> m_data;
  std::size_t m_pos = 0;
  bool m_ok = true;
};

Bytes framed(const Bytes& payload) {
  // Encoders below never exceed the bound, so framing cannot fail.
  return framePacket(payload).value_or(Bytes{});
}

}  // namespace

// ---------------------------------------------------------------- commands

Bytes encodeCommand(std::uint8_t number) { return framed(Bytes{number}); }

Bytes encodeCommand(std::uint8_t number, int argument) {
  argument = std::clamp(argument, -65535, 65535);
  Bytes payload{number, argument >= 0 ? kArgInt : kArgNegInt};
  putU16(payload, static_cast<std::uint16_t>(argument >= 0 ? argument : -argument));
  return framed(payload);
}

Bytes encodeCommand(std::uint8_t number, std::string_view text) {
  const std::size_t max_text = kMaxPayload - 3;  // number, type, length byte
  text = text.substr(0, std::min(text.size(), max_text));
  Bytes payload{number, kArgString, static_cast<std::uint8_t>(text.size())};
  payload.insert(payload.end(), text.begin(), text.end());
  return framed(payload);
}

Bytes encodeCommand(const ClientCommand& c) {
  switch (c.arg_type) {
    case ClientCommand::ArgType::None: return encodeCommand(c.number);
    case ClientCommand::ArgType::Int: return encodeCommand(c.number, c.int_arg);
    case ClientCommand::ArgType::String: return encodeCommand(c.number, c.string_arg);
  }
  return encodeCommand(c.number);
}

Bytes encodeVel2(int left_units, int right_units) {
  const auto left = static_cast<std::uint8_t>(static_cast<std::int8_t>(std::clamp(left_units, -128, 127)));
  const auto right = static_cast<std::uint8_t>(static_cast<std::int8_t>(std::clamp(right_units, -128, 127)));
  return encodeCommand(command::kVel2, (left << 8) | right);
}

std::pair<int, int> vel2Wheels(int argument) {
  const auto raw = static_cast<std::uint16_t>(argument);
  return {static_cast<std::int8_t>(raw >> 8), static_cast<std::int8_t>(raw & 0xFF)};
}

Result<ClientCommand> decodeClientCommand(std::span<const std::uint8_t> payload) {
  if (payload.empty()) return makeError("P2OS command: empty payload");
  ClientCommand c;
  c.number = payload[0];
  if (payload.size() == 1) return c;
  const std::uint8_t type = payload[1];
  const std::string where = "P2OS command " + std::to_string(c.number) + ": ";
  if (type == kArgInt || type == kArgNegInt) {
    if (payload.size() < 4) return makeError(where + "integer argument truncated");
    const int magnitude = payload[2] | (payload[3] << 8);
    c.arg_type = ClientCommand::ArgType::Int;
    c.int_arg = type == kArgInt ? magnitude : -magnitude;
    return c;
  }
  if (type == kArgString) {
    if (payload.size() < 3 || payload.size() < 3u + payload[2])
      return makeError(where + "string argument truncated");
    c.arg_type = ClientCommand::ArgType::String;
    c.string_arg.assign(payload.begin() + 3, payload.begin() + 3 + payload[2]);
    return c;
  }
  return makeError(where + "unknown argument type " + std::to_string(type));
}

// ---------------------------------------------------------------- robot packets

RobotPacketType classifyRobotPacket(std::span<const std::uint8_t> payload) {
  if (payload.empty()) return RobotPacketType::Other;
  switch (payload[0]) {
    case 0: return RobotPacketType::Sync0;
    case 1: return RobotPacketType::Sync1;
    case 2: return RobotPacketType::Sync2;
    case kSipStopped:
    case kSipMoving: return RobotPacketType::StandardSip;
    case kConfigPacket: return RobotPacketType::Config;
    case 0xFE:
    case 0xFF: return RobotPacketType::Reset;
    default: return RobotPacketType::Other;
  }
}

Bytes encodeSyncEcho(std::uint8_t sync_number) { return framed(Bytes{sync_number}); }

Bytes encodeSync2Echo(const RobotIdentity& id) {
  Bytes payload{command::kSync2};
  // Each string is cut so that the three always fit one packet.
  for (const std::string* s : {&id.name, &id.robot_class, &id.subclass}) {
    const std::string_view text = std::string_view(*s).substr(0, std::min<std::size_t>(s->size(), 60));
    payload.insert(payload.end(), text.begin(), text.end());
    payload.push_back(0);
  }
  return framed(payload);
}

Result<RobotIdentity> decodeSync2Echo(std::span<const std::uint8_t> payload) {
  if (payload.empty() || payload[0] != command::kSync2) return makeError("P2OS: not a SYNC2 echo");
  RobotIdentity id;
  std::size_t pos = 1;
  for (std::string* target : {&id.name, &id.robot_class, &id.subclass}) {
    const auto end = std::find(payload.begin() + static_cast<std::ptrdiff_t>(pos), payload.end(), 0);
    if (end == payload.end()) {
      return makeError("P2OS SYNC2 echo: string at byte " + std::to_string(pos) + " not NUL-terminated");
    }
    target->assign(payload.begin() + static_cast<std::ptrdiff_t>(pos), end);
    pos = static_cast<std::size_t>(end - payload.begin()) + 1;
  }
  return id;
}

Bytes encodeSip(const StandardSip& s) {
  Bytes p{s.moving ? kSipMoving : kSipStopped};
  putU16(p, s.x_raw);
  putU16(p, s.y_raw);
  putI16(p, s.th_raw);
  putI16(p, s.left_vel_mm_s);
  putI16(p, s.right_vel_mm_s);
  p.push_back(s.battery_dv);
  putU16(p, s.stall_bumpers);
  putI16(p, s.control);
  putU16(p, s.flags);
  p.push_back(s.compass);
  // No robot has more than kMaxSonars, and 20 header bytes + 3 per sonar + 12 trailing then fit one packet.
  const std::size_t sonars = std::min(s.sonars.size(), kMaxSonars);
  p.push_back(static_cast<std::uint8_t>(sonars));
  for (std::size_t i = 0; i < sonars; ++i) {
    p.push_back(s.sonars[i].number);
    putU16(p, s.sonars[i].range_mm);
  }
  for (const std::uint8_t b : {s.grip_state, s.anport, s.analog, s.digin, s.digout}) p.push_back(b);
  putU16(p, s.battery_x10);
  p.push_back(s.charge_state);
  putI16(p, s.rot_vel_ddeg_s);
  putU16(p, s.fault_flags);
  return framed(p);
}

Result<StandardSip> decodeSip(std::span<const std::uint8_t> payload) {
  if (payload.empty() || (payload[0] != kSipStopped && payload[0] != kSipMoving))
    return makeError("P2OS: not a standard SIP");
  StandardSip s;
  s.moving = payload[0] == kSipMoving;
  Reader r(payload.subspan(1));
  s.x_raw = r.u16();
  s.y_raw = r.u16();
  s.th_raw = r.i16();
  s.left_vel_mm_s = r.i16();
  s.right_vel_mm_s = r.i16();
  s.battery_dv = r.u8();
  s.stall_bumpers = r.u16();
  s.control = r.i16();
  s.flags = r.u16();
  s.compass = r.u8();
  const std::uint8_t sonar_count = r.u8();
  if (!r.ok()) return makeError("P2OS SIP: truncated before the sonar count (" +
                                std::to_string(payload.size()) + " bytes)");
  // More sonars than any robot has is corruption; accepting it would also give a SIP that cannot be re-encoded
  // in one packet with its tail (fuzz finding F9, docs/hardening.md).
  if (sonar_count > kMaxSonars) {
    return makeError("P2OS SIP: " + std::to_string(sonar_count) + " sonar readings announced, at most " +
                     std::to_string(kMaxSonars) + " exist");
  }
  if (!r.has(3u * sonar_count)) {
    return makeError("P2OS SIP: " + std::to_string(sonar_count) + " sonar readings announced, only " +
                     std::to_string(r.remaining()) + " bytes left");
  }
  for (std::uint8_t i = 0; i < sonar_count; ++i) {
    SonarReading reading;
    reading.number = r.u8();
    reading.range_mm = r.u16();
    s.sonars.push_back(reading);
  }
  // Optional tail, field by field: older firmware stops early, newer appends more (ignored).
  for (std::uint8_t* b : {&s.grip_state, &s.anport, &s.analog, &s.digin, &s.digout}) {
    if (r.has(1)) *b = r.u8();
  }
  if (r.has(2)) s.battery_x10 = r.u16();
  if (r.has(1)) s.charge_state = r.u8();
  if (r.has(2)) s.rot_vel_ddeg_s = r.i16();
  if (r.has(2)) s.fault_flags = r.u16();
  return s;
}

// ---------------------------------------------------------------- SI helpers

std::int16_t headingFromRad(double heading_rad) {
  long units = std::lround(heading_rad / kAngleUnit_rad) % 4096;
  if (units >= 2048) units -= 4096;
  if (units < -2048) units += 4096;
  return static_cast<std::int16_t>(units);
}

PositionUnwrapper::PositionUnwrapper(int bits) : m_bits(std::clamp(bits, 2, 16)) {}

std::int64_t PositionUnwrapper::update(std::uint16_t raw) {
  const std::uint32_t modulus = 1u << m_bits;
  const std::uint32_t value = raw & (modulus - 1);
  if (!m_started) {
    m_started = true;
    m_last = value;
    m_position = value;
    return m_position;
  }
  std::int64_t delta = static_cast<std::int64_t>((value - m_last) & (modulus - 1));
  if (delta >= static_cast<std::int64_t>(modulus / 2)) delta -= modulus;
  m_last = value;
  m_position += delta;
  return m_position;
}

}  // namespace slamr::p2os
