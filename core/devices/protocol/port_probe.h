#pragma once
// Which of our devices sits on a serial port: the bytes to send and how to recognise the answer, as a
// step machine the caller drives (open the port, run each step: set the baud rate, write, read for up to
// listen_s while feeding what arrives). Pure: no I/O, no Qt; core/devices/port_detector.h opens the ports.
//
// Order: listen first (an ID-12 talks only when a tag is in range; a Pioneer left open by a crashed client
// streams SIPs), then SCIP 2.0 VV at each URG rate, then the P2OS SYNC0-1-2 handshake at each Pioneer
// rate. Each device ignores the others' probes: a URG answers SYNC bytes with nothing useful, a Pioneer
// drops "VV\n" as non-packet bytes, and the ID-12 never reads. Recognition needs a checksummed answer of
// the expected kind, so a port that sends noise is never taken for a device.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/devices/protocol/id12.h"
#include "core/devices/protocol/p2os.h"
#include "core/devices/protocol/scip2_host.h"

namespace slamr::probe {

enum class DeviceKind { Laser, Base, Rfid };

struct Identification {
  DeviceKind kind = DeviceKind::Laser;
  std::string model;   // "URG-04LX", "P3-AT"; empty when the device did not say (a Pioneer already open)
  std::string serial;  // the URG's SERI; empty for the others
  std::string name;    // the Pioneer's robot name (SYNC2), the ID-12's first tag
  int baud_rate = 0;   // the rate it answered at (meaningless on USB CDC-ACM and ptys, which take any)
};

// What a port turned out to be once every step ran (or one identified it).
enum class Verdict {
  Identified,    // identification() says what
  Silent,        // not one byte in any step: maybe the ID-12 with no tag in range
  Unrecognised,  // it sent bytes, none of them an answer we know
};

struct ProbeStep {
  int baud_rate = 9600;
  std::string bytes;    // written after switching to baud_rate; empty: only listen
  double listen_s = 0;  // wall seconds to read for; the step ends early when feed() returns true
};

struct ProbeOptions {
  int listen_baud_rate = 9600;  // the ID-12's fixed rate
  double listen_s = 0.4;        // a tag frame or two SIPs (10 Hz) fit
  // The panel's default first (USB CDC-ACM ignores the rate), then the RS-232 factory rate.
  std::vector<int> laser_baud_rates{115200, 19200, 57600};
  double laser_reply_s = 0.4;
  std::vector<int> base_baud_rates{9600, 115200, 38400};
  double base_reply_s = 0.4;  // per handshake step; ARIA waits 1 s, a probe need not
};

class PortProbe {
 public:
  explicit PortProbe(ProbeOptions options = {});

  // The next step to run; nullopt once the port is identified or every step ran.
  std::optional<ProbeStep> nextStep();
  // Bytes read during the current step. True when the step got its answer (go to the next step now).
  bool feed(std::string_view bytes);

  Verdict verdict() const;
  const std::optional<Identification>& identification() const { return m_found; }
  std::uint64_t bytesHeard() const { return m_bytes_heard; }

 private:
  enum class Stage { Listen, Laser, BaseSync0, BaseSync1, BaseSync2, Done };

  bool feedListen(std::string_view bytes);
  bool feedLaser(std::string_view bytes);
  bool feedBase(std::string_view bytes);
  std::optional<ProbeStep> laserStep();
  std::optional<ProbeStep> baseStep();

  ProbeOptions m_options;
  Stage m_stage = Stage::Listen;
  bool m_started = false;        // the current stage's step was handed out
  bool m_answered = false;       // the current step got its answer
  std::size_t m_rate_index = 0;  // into the current device's baud list
  int m_baud_rate = 0;
  std::uint64_t m_bytes_heard = 0;
  int m_sips_heard = 0;
  std::optional<Identification> m_found;
  id12::Decoder m_id12;
  p2os::PacketDecoder m_p2os;
  scip2::HostParser m_scip;
};

// "URG-04LX" out of VV's PROD ("SOKUIKI Sensor URG-04LX"): the word naming the model, else the whole text.
std::string laserModel(std::string_view product);
// "P3-AT" out of SYNC2's subclass ("P3AT-SH", "p3dx"): the vendor's spelling, else the subclass as given.
std::string baseModel(std::string_view subclass);

}  // namespace slamr::probe
