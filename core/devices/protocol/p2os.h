#pragma once
// Pioneer 3 (ARCOS / P2OS / AROS) client protocol: packet framing, the client's commands, the robot's
// SYNC echoes and standard SIP, in both directions (driver and simulator). Raw units in the structs,
// SI conversions in the helpers at the bottom. Pure: no I/O, no Qt.
//
// Packet: 0xFA 0xFB, count (payload bytes + 2, at most 200), payload, checksum (16 bits, high byte
// first). Integers inside payloads are little-endian.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/devices/protocol/codec_counters.h"

namespace slamr::p2os {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint8_t kHeader0 = 0xFA;
inline constexpr std::uint8_t kHeader1 = 0xFB;
inline constexpr std::size_t kMaxCount = 200;               // largest count byte
inline constexpr std::size_t kMaxPayload = kMaxCount - 2;   // 198
inline constexpr std::size_t kMaxSonars = 32;  // ARCOS drives at most four banks of eight sonars

// Client command numbers. Several share a number; the robot tells them apart by its state
// (handshake or open): SYNC0/PULSE, SYNC1/OPEN, SYNC2/CLOSE.
namespace command {
inline constexpr std::uint8_t kSync0 = 0, kPulse = 0, kSync1 = 1, kOpen = 1, kSync2 = 2, kClose = 2;
inline constexpr std::uint8_t kPolling = 3, kEnable = 4, kSetA = 5, kSetV = 6, kSetO = 7, kMove = 8;
inline constexpr std::uint8_t kRotate = 9, kSetRV = 10, kVel = 11, kHead = 12, kDHead = 13;
inline constexpr std::uint8_t kConfig = 18, kRVel = 21, kSetRA = 23, kSonar = 28, kStop = 29;
inline constexpr std::uint8_t kVel2 = 32, kHostBaud = 50, kEStop = 55;
inline constexpr std::uint8_t kBatteryInfo = 62;  // also the old "simulator exit": never exit on it
}  // namespace command

// Argument type bytes.
inline constexpr std::uint8_t kArgInt = 0x3B;     // positive integer, 2 bytes little-endian
inline constexpr std::uint8_t kArgNegInt = 0x1B;  // negative integer, magnitude follows
inline constexpr std::uint8_t kArgString = 0x2B;  // length byte, then the characters

// Robot packet types (first payload byte).
inline constexpr std::uint8_t kSipStopped = 0x32;
inline constexpr std::uint8_t kSipMoving = 0x33;
inline constexpr std::uint8_t kConfigPacket = 0x20;

// Sum of the payload as big-endian 16-bit pairs, masked to 16 bits; an odd last byte is XOR-ed in.
std::uint16_t checksum(std::span<const std::uint8_t> payload);
// Header + count + payload + checksum. Fails when the payload is empty or longer than 198 bytes.
Result<Bytes> framePacket(std::span<const std::uint8_t> payload);

// Fragment-safe packet splitter for either direction: returns the payload of every packet whose
// checksum matches. Non-packet bytes (ARIA's "WMS2\r") are skipped; after a bad checksum or an
// impossible count it resumes one byte after the rejected header, so a packet hidden behind a
// corrupt one is still found. Memory is bounded by one maximal packet plus the fed chunk.
class PacketDecoder {
 public:
  std::vector<Bytes> feed(std::span<const std::uint8_t> bytes);
  const protocol::CodecCounters& counters() const { return m_counters; }
  void reset() { m_buffer.clear(); }
  std::size_t bufferedBytes() const { return m_buffer.size(); }  // below 3 + kMaxCount between feeds

 private:
  void scan(std::vector<Bytes>& out);
  Bytes m_buffer;
  protocol::CodecCounters m_counters;
};

// ---- Client → robot commands.
struct ClientCommand {
  enum class ArgType { None, Int, String };
  std::uint8_t number = 0;
  ArgType arg_type = ArgType::None;
  int int_arg = 0;          // signed: a 0x1B argument gives minus its magnitude
  std::string string_arg;   // ArgType::String

  bool operator==(const ClientCommand&) const = default;
};

Bytes encodeCommand(std::uint8_t number);                         // no argument
Bytes encodeCommand(std::uint8_t number, int argument);           // clamped to ±65535
Bytes encodeCommand(std::uint8_t number, std::string_view text);  // cut to fit one packet
Bytes encodeCommand(const ClientCommand& command);
// VEL2: left and right wheel speeds in the robot's VEL2 units (20 mm/s on a P3), −128..127 each.
Bytes encodeVel2(int left_units, int right_units);
// The (left, right) wheel units packed in a VEL2 argument (high byte left, low byte right, signed).
std::pair<int, int> vel2Wheels(int argument);
Result<ClientCommand> decodeClientCommand(std::span<const std::uint8_t> payload);

// ---- Robot → client.
enum class RobotPacketType { Sync0, Sync1, Sync2, StandardSip, Config, Reset, Other };
// Reset is 0xFE/0xFF (controller reset: ARIA drops the connection at once).
RobotPacketType classifyRobotPacket(std::span<const std::uint8_t> payload);

// The SYNC2 echo's three NUL-terminated strings.
struct RobotIdentity {
  std::string name;         // e.g. "Pioneer3"
  std::string robot_class;  // "Pioneer"
  std::string subclass;     // "P3AT-SH", "P3DX-SH": ARIA compares it in lower case and needs a known one
  bool operator==(const RobotIdentity&) const = default;
};
Bytes encodeSyncEcho(std::uint8_t sync_number);  // the SYNC0 / SYNC1 echo (also SYNC2 without strings)
Bytes encodeSync2Echo(const RobotIdentity& identity);
Result<RobotIdentity> decodeSync2Echo(std::span<const std::uint8_t> payload);

struct SonarReading {
  std::uint8_t number = 0;
  std::uint16_t range_mm = 0;
  bool operator==(const SonarReading&) const = default;
};

// Standard SIP (0x32 stopped, 0x33 moving), raw units. Fields after the sonar pairs are read when
// present and otherwise left at their defaults; anything newer firmware appends is ignored.
struct StandardSip {
  bool moving = false;              // type 0x33
  std::uint16_t x_raw = 0;          // XPOS mm; old firmware wraps at 15 bits (PositionUnwrapper)
  std::uint16_t y_raw = 0;          // YPOS mm
  std::int16_t th_raw = 0;          // THPOS, 4096 units per turn, counter-clockwise
  std::int16_t left_vel_mm_s = 0;   // L VEL
  std::int16_t right_vel_mm_s = 0;  // R VEL
  std::uint8_t battery_dv = 0;      // BATTERY, 0.1 V
  std::uint16_t stall_bumpers = 0;  // bit 0 left stall, 1-7 rear bumpers, bit 8 right stall, 9-15 front
  std::int16_t control = 0;         // CONTROL: heading setpoint, angle units
  std::uint16_t flags = 0;          // FLAGS: bit 0 motors enabled, bit 5 stop button
  std::uint8_t compass = 0;         // COMPASS, 2° units
  std::vector<SonarReading> sonars;  // the sonars updated in this cycle
  // After the sonars (optional on the wire; encodeSip always writes them).
  std::uint8_t grip_state = 0, anport = 0, analog = 0, digin = 0, digout = 0;
  std::uint16_t battery_x10 = 0;    // BATTERYX10, 0.1 V
  std::uint8_t charge_state = 0;
  std::int16_t rot_vel_ddeg_s = 0;  // ROTVEL, 0.1 °/s
  std::uint16_t fault_flags = 0;

  bool motorsEnabled() const { return (flags & 0x01) != 0; }
  bool stopButton() const { return (flags & 0x20) != 0; }
  bool leftStall() const { return (stall_bumpers & 0x0001) != 0; }
  bool rightStall() const { return (stall_bumpers & 0x0100) != 0; }
  bool operator==(const StandardSip&) const = default;
};
Bytes encodeSip(const StandardSip& sip);  // the framed packet
Result<StandardSip> decodeSip(std::span<const std::uint8_t> payload);

// ---- SI conversions (the only place raw units become SI).
inline constexpr double kAngleUnit_rad = 2.0 * 3.14159265358979323846 / 4096.0;  // ≈ 0.001534
inline double mmToM(double mm) { return mm * 0.001; }
inline double headingToRad(std::int16_t th_raw) { return th_raw * kAngleUnit_rad; }
// The nearest raw heading for `heading_rad`, wrapped into −2048..2047.
std::int16_t headingFromRad(double heading_rad);
inline double batteryVolts(std::uint8_t battery_dv) { return battery_dv * 0.1; }
// Forward speed from the two wheel speeds, m/s.
inline double forwardSpeed_mps(const StandardSip& s) {
  return mmToM((s.left_vel_mm_s + s.right_vel_mm_s) * 0.5);
}

// Turns successive wrapping XPOS or YPOS readings into a continuous position in mm: each step is
// taken as the shortest way round the `bits`-bit circle (15 for old firmware, as ARIA masks it).
class PositionUnwrapper {
 public:
  explicit PositionUnwrapper(int bits = 15);
  // The continuous position after `raw`; the first reading sets the origin to its own value.
  std::int64_t update(std::uint16_t raw);
  void reset() { m_started = false; }

 private:
  int m_bits;
  bool m_started = false;
  std::uint32_t m_last = 0;
  std::int64_t m_position = 0;
};

}  // namespace slamr::p2os
