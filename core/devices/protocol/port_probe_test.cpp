#include "core/devices/protocol/port_probe.h"

#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "core/devices/protocol/testing/protocol_test_support.h"
#include "core/devices/protocol/scip2_device.h"

namespace slamr::probe {
namespace {

// A device's answer to one step (what it writes back while the probe listens).
using Responder = std::function<std::string(const ProbeStep&)>;

std::string asString(const p2os::Bytes& bytes) { return {bytes.begin(), bytes.end()}; }

// Runs the probe to its end; each answer arrives in pieces of 1..7 bytes, as a serial port delivers it.
int run(PortProbe& probe, const Responder& device) {
  std::mt19937 rng(3);
  int steps = 0;
  while (auto step = probe.nextStep()) {
    ++steps;
    for (const std::string& piece : protocol::testing::fragments(device(*step), 7, rng)) {
      if (probe.feed(piece)) break;
    }
  }
  return steps;
}

// A URG that answers VV at one bit rate only (the host's RS-232 rate must match).
Responder urg(int baud_rate) {
  return [baud_rate](const ProbeStep& step) -> std::string {
    if (step.baud_rate != baud_rate || step.bytes.find("VV\n") == std::string::npos) return {};
    const scip2::VersionInfo info{"Hokuyo Automatic Co.,Ltd.", "SOKUIKI Sensor URG-04LX", "3.3.00", "SCIP 2.0",
                                  "H1234"};
    return scip2::replyVersion("VV", info);
  };
}

// A Pioneer waiting for a client: echoes SYNC0 and SYNC1, names itself at SYNC2, at `baud_rate` only.
Responder pioneer(int baud_rate, int last_sync_answered = 2) {
  return [=](const ProbeStep& step) -> std::string {
    if (step.baud_rate != baud_rate || step.bytes.empty()) return {};
    p2os::PacketDecoder decoder;
    const auto packets = decoder.feed({reinterpret_cast<const std::uint8_t*>(step.bytes.data()), step.bytes.size()});
    if (packets.size() != 1) return {};
    const int number = packets[0][0];
    if (number > last_sync_answered) return {};
    if (number == 2) return asString(p2os::encodeSync2Echo({"Robbie", "Pioneer", "P3AT-SH"}));
    return asString(p2os::encodeSyncEcho(static_cast<std::uint8_t>(number)));
  };
}

TEST(PortProbe, FindsTheUrgAtItsBitRate) {
  PortProbe probe;
  run(probe, urg(57600));
  ASSERT_EQ(probe.verdict(), Verdict::Identified);
  const Identification& id = *probe.identification();
  EXPECT_EQ(id.kind, DeviceKind::Laser);
  EXPECT_EQ(id.model, "URG-04LX");
  EXPECT_EQ(id.serial, "H1234");
  EXPECT_EQ(id.baud_rate, 57600);
}

TEST(PortProbe, StopsAtTheFirstAnswer) {
  PortProbe probe;
  // Listen, then the first URG rate answers: no further step.
  EXPECT_EQ(run(probe, urg(115200)), 2);
  EXPECT_EQ(probe.identification()->kind, DeviceKind::Laser);
}

TEST(PortProbe, HandshakesWithThePioneerAndReadsItsModel) {
  PortProbe probe;
  run(probe, pioneer(115200));
  ASSERT_EQ(probe.verdict(), Verdict::Identified);
  const Identification& id = *probe.identification();
  EXPECT_EQ(id.kind, DeviceKind::Base);
  EXPECT_EQ(id.model, "P3-AT");
  EXPECT_EQ(id.name, "Robbie");
  EXPECT_EQ(id.baud_rate, 115200);
}

TEST(PortProbe, ASyncEchoAloneIsNotAPioneer) {
  // Something that happens to echo SYNC0 but never completes the handshake.
  PortProbe probe;
  run(probe, pioneer(9600, 0));
  EXPECT_EQ(probe.verdict(), Verdict::Unrecognised);
}

TEST(PortProbe, RecognisesAReaderThatSeesATag) {
  PortProbe probe;
  const std::string frame = *id12::encodeFrame("0C000621A5");
  run(probe, [&](const ProbeStep& step) { return step.bytes.empty() ? frame : std::string(); });
  ASSERT_EQ(probe.verdict(), Verdict::Identified);
  EXPECT_EQ(probe.identification()->kind, DeviceKind::Rfid);
  EXPECT_EQ(probe.identification()->name, "0C000621A5");
}

TEST(PortProbe, RecognisesAPioneerAlreadyStreaming) {
  PortProbe probe;
  p2os::StandardSip sip;
  sip.battery_dv = 125;
  const std::string sips = asString(p2os::encodeSip(sip)) + asString(p2os::encodeSip(sip));
  run(probe, [&](const ProbeStep& step) { return step.bytes.empty() ? sips : std::string(); });
  ASSERT_EQ(probe.verdict(), Verdict::Identified);
  EXPECT_EQ(probe.identification()->kind, DeviceKind::Base);
  EXPECT_TRUE(probe.identification()->model.empty());
}

TEST(PortProbe, ASilentPortRunsEveryStepAndSaysSo) {
  PortProbe probe;
  const ProbeOptions defaults;
  const int steps = run(probe, [](const ProbeStep&) { return std::string(); });
  EXPECT_EQ(steps, static_cast<int>(1 + defaults.laser_baud_rates.size() + defaults.base_baud_rates.size()));
  EXPECT_EQ(probe.verdict(), Verdict::Silent);
  EXPECT_FALSE(probe.identification());
}

TEST(PortProbe, NoiseIsNeverADevice) {
  for (unsigned seed = 1; seed <= 200; ++seed) {
    std::mt19937 rng(seed);
    PortProbe probe;
    run(probe, [&](const ProbeStep&) { return protocol::testing::randomBytes(600, rng); });
    EXPECT_EQ(probe.verdict(), Verdict::Unrecognised) << "seed " << seed;
    EXPECT_GT(probe.bytesHeard(), 0u);
  }
}

TEST(PortProbe, ModelNames) {
  EXPECT_EQ(laserModel("SOKUIKI Sensor URG-04LX"), "URG-04LX");
  EXPECT_EQ(laserModel("UTM-30LX"), "UTM-30LX");
  EXPECT_EQ(laserModel("Laser scanner"), "Laser scanner");
  EXPECT_EQ(baseModel("P3AT-SH"), "P3-AT");
  EXPECT_EQ(baseModel("p3dx"), "P3-DX");
  EXPECT_EQ(baseModel("PowerBot"), "PowerBot");
}

}  // namespace
}  // namespace slamr::probe
