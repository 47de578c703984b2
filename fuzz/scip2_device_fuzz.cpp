// SCIP 2.0 sensor side (the URG emulator): the host's bytes into commands.
// Invariants: fragment safety (same commands and counters however the bytes are cut), an accepted scan
// request lies inside the sensor's range, and a GD/GS reply built for it reads back through the host
// parser as the same request with the same values.
#include <cstddef>
#include <cstdint>

#include "core/devices/protocol/scip2_device.h"
#include "core/devices/protocol/scip2_host.h"
#include "fuzz/fuzz_support.h"

namespace {

using slamr::scip2::Command;
using slamr::scip2::CommandType;
using slamr::scip2::DeviceParser;

bool sameCommand(const Command& a, const Command& b) {
  return a.type == b.type && a.echo == b.echo && a.tag == b.tag && a.error == b.error && a.scan == b.scan &&
         a.bit_rate == b.bit_rate && a.motor_speed == b.motor_speed && a.time_mode == b.time_mode;
}

std::vector<Command> feedAll(DeviceParser& parser, const std::vector<std::string_view>& pieces) {
  std::vector<Command> all;
  for (const auto piece : pieces)
    for (auto& command : parser.feed(piece)) all.push_back(std::move(command));
  return all;
}

bool printable(std::string_view text) {
  for (const char c : text)
    if (c < 0x20 || c > 0x7E) return false;
  return true;
}

// A single-scan command the emulator accepted must produce a reply the driver understands.
void checkScanRoundTrip(const Command& command, const slamr::scip2::SensorParameters& params) {
  using slamr::scip2::ScanCommand;
  if (command.type != CommandType::Scan || !command.ok()) return;
  SLAMR_FUZZ_CHECK(slamr::scip2::validateScanRange(command.scan, params).empty());
  // An accepted command has a tag the host can read back (finding F1, fixed); a non-printable body is
  // never an accepted scan command.
  SLAMR_FUZZ_CHECK(printable(command.echo));
  if (command.scan.command != ScanCommand::GD && command.scan.command != ScanCommand::GS) return;
  const int count = command.scan.valueCount();
  SLAMR_FUZZ_CHECK(count > 0 && count <= params.ares);
  std::vector<std::uint32_t> ranges(static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < ranges.size(); ++i) ranges[i] = static_cast<std::uint32_t>(20 + (7 * i) % 4000);  // fits 2-char GS values
  const std::string reply = slamr::scip2::replyScan(command.echo, "00", command.scan.command, 1234, ranges);
  slamr::scip2::HostParser host;
  const auto replies = host.feed(reply);
  SLAMR_FUZZ_CHECK(replies.size() == 1);
  const auto scan = slamr::scip2::parseScan(replies[0]);
  SLAMR_FUZZ_CHECK(scan.has_value());
  SLAMR_FUZZ_CHECK(scan->request == command.scan);
  SLAMR_FUZZ_CHECK(scan->tag == command.tag);
  SLAMR_FUZZ_CHECK(scan->timestamp_ms == 1234);
  SLAMR_FUZZ_CHECK(scan->ranges_mm == ranges);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = slamr::fuzz::asText(data, size);
  const auto params = slamr::scip2::urg04lxParameters();

  // The line parser on its own, on the raw input as one line.
  const Command direct = slamr::scip2::parseCommandLine(bytes, params);
  checkScanRoundTrip(direct, params);

  DeviceParser whole(params);
  const auto commands = feedAll(whole, {bytes});
  for (const auto& command : commands) checkScanRoundTrip(command, params);

  const auto singles = slamr::fuzz::singleBytes(bytes);
  DeviceParser by_byte(params);
  const auto commands_by_byte = feedAll(by_byte, singles);
  DeviceParser by_piece(params);
  const auto commands_by_piece = feedAll(by_piece, slamr::fuzz::pieces(bytes));
  for (const auto* other : {&commands_by_byte, &commands_by_piece}) {
    SLAMR_FUZZ_CHECK(other->size() == commands.size());
    for (std::size_t i = 0; i < commands.size(); ++i) SLAMR_FUZZ_CHECK(sameCommand((*other)[i], commands[i]));
  }
  SLAMR_FUZZ_CHECK(by_byte.counters() == whole.counters());
  SLAMR_FUZZ_CHECK(by_piece.counters() == whole.counters());
  return 0;
}
