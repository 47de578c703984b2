#pragma once
// The Hokuyo URG-04LX, sensor side of SCIP 2.0, as a pure state machine: bytes from the host and head
// revolutions (UrgRawScan, every 100 ms of sim time) go in, the bytes the sensor would send come out.
// No I/O, so every handshake can be tested without a pty. What urg_library relies on is honoured: the
// opening bare LF is ignored, QT answers 00P at once, SCIP2.0 answers 0E in 2.0 mode (or "0" from
// SCIP 1.1), MD/MS stream each scan with the remaining count, and TM mode answers 0E to anything but TM.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/devices/protocol/scip2_device.h"
#include "core/sim/urg_model.h"

namespace slamr::sim {

struct UrgEmulatorOptions {
  scip2::SensorParameters params = scip2::urg04lxParameters();
  scip2::VersionInfo version{"Hokuyo Automatic Co.,Ltd.", "SOKUIKI Sensor URG-04LX",
                             "3.3.00,08/04/16(20-4095[mm],240[deg])", "SCIP 2.0", "SIM00001"};
  bool starts_in_scip11 = false;          // old firmware: SCIP 1.1 until the host sends "SCIP2.0"
  std::uint32_t timestamp_offset_ms = 0;  // sensor clock at sim time 0 (as UrgOptions)
};

class UrgEmulator {
 public:
  explicit UrgEmulator(UrgEmulatorOptions options = {});

  // Bytes from the host at sim time time_s (fragments welcome); returns the replies.
  std::string onHostBytes(std::string_view bytes, double time_s);
  // One revolution of the head: the streamed MD/MS scan and the answers to pending GD/GS, if any.
  std::string onScan(const UrgRawScan& scan);
  // Back to the power-on state (client reconnect, unplug): laser off, no stream, initial protocol.
  void powerUp();

  bool laserOn() const { return m_laser_on; }
  bool streaming() const { return m_stream.has_value(); }
  bool scip2Mode() const { return m_scip2; }
  const protocol::CodecCounters& counters() const { return m_parser.counters(); }

 private:
  struct Stream {
    scip2::Command command;
    int remaining = 0;  // scans still to send after the next one; unused when forever
    bool forever = true;
    int skip = 0;       // scans to skip before the next one is sent
  };

  std::string answer(const scip2::Command& command, double time_s);
  std::string answerScip11(const scip2::Command& command);
  std::string answerScan(const scip2::Command& command);
  std::string statusInfo(const scip2::Command& command, double time_s) const;
  std::string streamed(const UrgRawScan& scan);
  std::uint32_t sensorClock_ms(double time_s) const;
  void stopMeasuring();

  UrgEmulatorOptions m_options;
  scip2::DeviceParser m_parser;
  bool m_scip2 = true;
  bool m_laser_on = false;
  bool m_time_sync = false;
  std::optional<Stream> m_stream;
  std::vector<scip2::Command> m_pending_single;  // GD/GS waiting for the next revolution
};

// The values a request carries, taken from one revolution: each cluster gives its smallest valid range
// (or the first error code when none is valid), as the sensor does.
std::vector<std::uint32_t> clusterRanges(const UrgRawScan& scan, const scip2::ScanRequest& request);

}  // namespace slamr::sim
