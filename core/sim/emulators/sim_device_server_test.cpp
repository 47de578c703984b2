#include "core/sim/emulators/sim_device_server.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <thread>

#include "core/devices/protocol/id12.h"
#include "core/devices/protocol/p2os.h"
#include "core/devices/protocol/scip2_host.h"
#include "core/sim/world_catalog.h"

namespace slamr::sim {
namespace {

namespace cmd = p2os::command;
using namespace std::chrono_literals;

// Generous bounds for things that happen within milliseconds: they only keep a broken build from hanging.
constexpr auto kPatience = 10s;

// The client end, opened with plain POSIX termios as a driver would.
class PtyClient {
 public:
  explicit PtyClient(const std::string& path) {
    m_fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (m_fd < 0) return;
    termios t{};
    ::tcgetattr(m_fd, &t);
    ::cfmakeraw(&t);
    ::cfsetspeed(&t, B115200);
    ::tcsetattr(m_fd, TCSANOW, &t);
  }
  ~PtyClient() { close(); }
  PtyClient(const PtyClient&) = delete;
  PtyClient& operator=(const PtyClient&) = delete;

  bool ok() const { return m_fd >= 0; }
  void close() {
    if (m_fd >= 0) ::close(m_fd);
    m_fd = -1;
  }
  void write(std::string_view bytes) const { ASSERT_EQ(::write(m_fd, bytes.data(), bytes.size()), ssize_t(bytes.size())); }
  void write(const p2os::Bytes& bytes) const {
    write(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  }

  // Reads until `done` returns true for the bytes received so far (each chunk is passed once), or the
  // patience runs out; returns false then, or when the port reports EOF/EIO (`hung_up`).
  bool readUntil(const std::function<bool(std::string_view chunk)>& done, bool* hung_up = nullptr) const {
    const auto deadline = std::chrono::steady_clock::now() + kPatience;
    char buffer[4096];
    while (std::chrono::steady_clock::now() < deadline) {
      pollfd p{m_fd, POLLIN, 0};
      ::poll(&p, 1, 20);
      const ssize_t n = ::read(m_fd, buffer, sizeof buffer);
      if (n > 0 && done(std::string_view(buffer, static_cast<std::size_t>(n)))) return true;
      if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
        if (hung_up) *hung_up = true;
        return false;
      }
      if (n < 0 && done({})) return true;  // let the caller act between reads (pulses)
    }
    return false;
  }

 private:
  int m_fd = -1;
};

template <typename Predicate>
bool eventually(Predicate predicate) {
  const auto deadline = std::chrono::steady_clock::now() + kPatience;
  while (std::chrono::steady_clock::now() < deadline) {
    if (predicate()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return false;
}

std::vector<scip2::Reply> laserReplies(const PtyClient& client, scip2::HostParser& host, std::size_t count) {
  std::vector<scip2::Reply> replies;
  client.readUntil([&](std::string_view chunk) {
    for (auto& r : host.feed(chunk)) replies.push_back(std::move(r));
    return replies.size() >= count;
  });
  return replies;
}

std::vector<p2os::Bytes> basePackets(const PtyClient& client, p2os::PacketDecoder& decoder, std::size_t count) {
  std::vector<p2os::Bytes> packets;
  client.readUntil([&](std::string_view chunk) {
    for (auto& p : decoder.feed({reinterpret_cast<const std::uint8_t*>(chunk.data()), chunk.size()}))
      packets.push_back(std::move(p));
    return packets.size() >= count;
  });
  return packets;
}

std::filesystem::path tempDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("slamr_sim_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

class ServerFixture : public ::testing::Test {
 protected:
  void startServer(SimServerOptions options = {}, std::optional<World> world = std::nullopt) {
    if (!world) {
      auto loaded = loadWorldByName("empty_square");
      ASSERT_TRUE(loaded.has_value()) << loaded.error().message;
      world = *loaded;
    }
    options.time_scale = 5.0;
    auto started = SimDeviceServer::start(*world, options);
    ASSERT_TRUE(started.has_value()) << started.error().message;
    server = std::move(*started);
  }

  void syncBase(const PtyClient& base, p2os::PacketDecoder& decoder) {
    for (std::uint8_t sync : {cmd::kSync0, cmd::kSync1, cmd::kSync2}) {
      base.write(p2os::encodeCommand(sync));
      const auto reply = basePackets(base, decoder, 1);
      ASSERT_EQ(reply.size(), 1u);
      ASSERT_EQ(reply[0][0], sync);
    }
  }

  std::unique_ptr<SimDeviceServer> server;
};

TEST_F(ServerFixture, LaserAnswersTheUrgLibraryOpeningOverThePty) {
  startServer();
  PtyClient laser(server->laserPath());
  ASSERT_TRUE(laser.ok()) << server->laserPath();
  scip2::HostParser host;
  laser.write("\nQT\n");
  laser.write("SCIP2.0\n");
  laser.write("PP\n");
  const auto replies = laserReplies(laser, host, 3);
  ASSERT_EQ(replies.size(), 3u);
  EXPECT_EQ(replies[0].echo, "QT");
  EXPECT_EQ(replies[0].status, "00");
  EXPECT_EQ(replies[1].echo, "SCIP2.0");
  EXPECT_EQ(replies[1].status, "0E");
  auto pp = scip2::parseParameters(replies[2]);
  ASSERT_TRUE(pp.has_value()) << pp.error().message;
  EXPECT_EQ(pp->dmin_mm, 20);
  EXPECT_EQ(pp->dmax_mm, 5600);
  EXPECT_EQ(pp->amin, 44);
  EXPECT_EQ(pp->amax, 725);
  EXPECT_EQ(pp->afrt, 384);
}

TEST_F(ServerFixture, LaserStreamsScansStampedInSimTime) {
  startServer();
  PtyClient laser(server->laserPath());
  scip2::HostParser host;
  laser.write("MD0044072501000\n");
  const auto replies = laserReplies(laser, host, 6);
  ASSERT_EQ(replies.size(), 6u);
  EXPECT_EQ(replies[0].status, "00");  // the acknowledgement
  std::vector<std::uint32_t> stamps;
  for (std::size_t i = 1; i < replies.size(); ++i) {
    auto scan = scip2::parseScan(replies[i]);
    ASSERT_TRUE(scan.has_value()) << scan.error().message;
    EXPECT_EQ(scan->ranges_mm.size(), 682u);
    stamps.push_back(scan->timestamp_ms);
  }
  for (std::size_t i = 1; i < stamps.size(); ++i) EXPECT_EQ(stamps[i] - stamps[i - 1], 100u);
}

TEST_F(ServerFixture, BaseHandshakesAndSendsSips) {
  startServer();
  PtyClient base(server->basePath());
  p2os::PacketDecoder decoder;
  base.write(std::string_view("WMS2\r"));
  syncBase(base, decoder);
  base.write(p2os::encodeCommand(cmd::kOpen, 1));
  const auto sips = basePackets(base, decoder, 3);
  ASSERT_EQ(sips.size(), 3u);
  for (const auto& payload : sips) EXPECT_EQ(p2os::classifyRobotPacket(payload), p2os::RobotPacketType::StandardSip);
}

TEST_F(ServerFixture, AReconnectingClientStartsAFreshHandshake) {
  startServer();
  p2os::PacketDecoder decoder;
  {
    PtyClient base(server->basePath());
    syncBase(base, decoder);
    base.write(p2os::encodeCommand(cmd::kOpen, 1));
    ASSERT_EQ(basePackets(base, decoder, 1).size(), 1u);
  }  // the client goes away without CLOSE
  ASSERT_TRUE(eventually([&] { return server->stats(SimDevice::Base).disconnects >= 1; }));
  PtyClient again(server->basePath());
  ASSERT_TRUE(again.ok());
  p2os::PacketDecoder fresh;
  syncBase(again, fresh);  // SYNC0 answered by its echo, not by a SIP
  EXPECT_GE(server->stats(SimDevice::Base).connects, 2u);
}

TEST_F(ServerFixture, UnplugRemovesThePortAndReplugRestoresTheSymlink) {
  const auto dir = tempDir("unplug");
  SimServerOptions options;
  options.symlink_dir = dir;
  startServer(options);
  const auto link = server->symlinkPath(SimDevice::Laser);
  EXPECT_EQ(link, dir / "laser");
  EXPECT_EQ(std::filesystem::read_symlink(link), server->laserPath());

  PtyClient old_client(link.string());
  ASSERT_TRUE(old_client.ok());
  ASSERT_TRUE(server->unplug(SimDevice::Laser).has_value());
  EXPECT_FALSE(server->plugged(SimDevice::Laser));
  EXPECT_EQ(server->laserPath(), "");
  EXPECT_FALSE(std::filesystem::is_symlink(link));
  bool hung_up = false;
  old_client.readUntil([](std::string_view) { return false; }, &hung_up);
  EXPECT_TRUE(hung_up);  // the client sees the cable go
  EXPECT_FALSE(server->unplug(SimDevice::Laser).has_value());

  ASSERT_TRUE(server->replug(SimDevice::Laser).has_value());
  EXPECT_TRUE(server->plugged(SimDevice::Laser));
  EXPECT_EQ(std::filesystem::read_symlink(link), server->laserPath());
  PtyClient new_client(link.string());
  ASSERT_TRUE(new_client.ok());
  scip2::HostParser host;
  new_client.write("QT\n");
  const auto replies = laserReplies(new_client, host, 1);
  ASSERT_EQ(replies.size(), 1u);
  EXPECT_EQ(replies[0].status, "00");
  EXPECT_EQ(server->stats(SimDevice::Laser).replugs, 1u);
  server->stop();
  EXPECT_FALSE(std::filesystem::is_symlink(link));
  std::filesystem::remove_all(dir);
}

TEST_F(ServerFixture, InjectedGarbageIsCountedByTheHostDecoders) {
  startServer();
  server->setFaults(SimDevice::Laser, FaultOptions{.garbage_probability = 1.0, .garbage_burst_max_bytes = 16});
  server->setFaults(SimDevice::Base, FaultOptions{.garbage_probability = 1.0, .garbage_burst_max_bytes = 16});
  PtyClient laser(server->laserPath());
  scip2::HostParser host;
  laser.write("MD0044072501000\n");
  const auto replies = laserReplies(laser, host, 8);
  EXPECT_GE(replies.size(), 5u);  // garbage before a reply costs that reply at most
  EXPECT_GT(host.counters().skipped_bytes + host.counters().malformed + host.counters().bad_checksum, 0u);

  PtyClient base(server->basePath());
  p2os::PacketDecoder decoder;
  base.write(p2os::encodeCommand(cmd::kSync0));
  ASSERT_EQ(basePackets(base, decoder, 1).size(), 1u);
  EXPECT_GT(decoder.counters().skipped_bytes, 0u);
  EXPECT_GT(server->stats(SimDevice::Laser).garbage_bytes, 0u);
}

TEST_F(ServerFixture, RfidFramesArriveWhenTheBaseDrivesPastATag) {
  World world;
  world.walls = {{{-5, -5}, {5, -5}}, {{5, -5}, {5, 5}}, {{5, 5}, {-5, 5}}, {{-5, 5}, {-5, -5}}};
  WorldObject pot;
  pot.name = "pot";
  pot.centre = {0.8, -0.5};
  pot.width_m = pot.height_m = 0.3;
  world.objects.push_back(pot);
  world.tags.push_back(WorldTag{"0C000621A5", "pot", "planta", Vec2{0.0, 0.15}});
  startServer({}, world);
  PtyClient rfid(server->rfidPath());
  PtyClient base(server->basePath());
  p2os::PacketDecoder decoder;
  syncBase(base, decoder);
  base.write(p2os::encodeCommand(cmd::kOpen, 1));
  base.write(p2os::encodeCommand(cmd::kEnable, 1));
  base.write(p2os::encodeCommand(cmd::kVel, 200));
  id12::Decoder tags;
  std::vector<std::string> ids;
  auto last_pulse = std::chrono::steady_clock::now();
  const bool read = rfid.readUntil([&](std::string_view chunk) {
    if (std::chrono::steady_clock::now() - last_pulse > 100ms) {  // well inside the 2 s (sim) watchdog
      base.write(p2os::encodeCommand(cmd::kPulse));
      last_pulse = std::chrono::steady_clock::now();
    }
    for (const auto& frame : tags.feed(chunk))
      if (frame.ok) ids.push_back(frame.tag_id);
    return !ids.empty();
  });
  ASSERT_TRUE(read);
  EXPECT_EQ(ids.front(), "0C000621A5");
  EXPECT_NEAR(server->truePose().x_m, 0.8, 0.5);
}

TEST_F(ServerFixture, GroundTruthIsLoggedInSimTime) {
  const auto dir = tempDir("truth");
  SimServerOptions options;
  options.ground_truth_path = dir / "truth.txt";
  startServer(options);
  ASSERT_TRUE(eventually([&] { return server->groundTruth().size() >= 10; }));
  server->stop();
  const auto truth = server->groundTruth();
  for (std::size_t i = 1; i < truth.size(); ++i) EXPECT_NEAR(truth[i].time_s - truth[i - 1].time_s, 0.1, 1e-9);
  std::ifstream file(options.ground_truth_path);
  std::string first;
  std::getline(file, first);
  EXPECT_EQ(first, "# slamr trajectory v1");
  std::size_t lines = 0;
  for (std::string line; std::getline(file, line);) lines += !line.empty() && line[0] != '#';
  EXPECT_EQ(lines, truth.size());
  std::filesystem::remove_all(dir);
}

TEST_F(ServerFixture, ADriveScriptMovesTheRobotWithoutAnyClient) {
  auto drive = loadDriveByName("empty_square");
  ASSERT_TRUE(drive.has_value()) << drive.error().message;
  SimServerOptions options;
  options.drive = *drive;
  startServer(options);
  const Pose2D start = server->truePose();
  ASSERT_TRUE(eventually([&] {
    const Pose2D now = server->truePose();
    return std::hypot(now.x_m - start.x_m, now.y_m - start.y_m) > 0.3;
  }));
}

TEST_F(ServerFixture, PauseFreezesSimTime) {
  auto drive = loadDriveByName("empty_square");
  ASSERT_TRUE(drive.has_value());
  SimServerOptions options;
  options.drive = *drive;
  startServer(options);
  ASSERT_TRUE(eventually([&] { return server->simTime_s() > 0.2; }));
  server->setPaused(true);
  const double frozen_s = server->simTime_s();
  const Pose2D frozen = server->truePose();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // 1 s of sim time at this scale
  EXPECT_EQ(server->simTime_s(), frozen_s);
  EXPECT_EQ(server->truePose().x_m, frozen.x_m);
  server->setPaused(false);
  EXPECT_TRUE(eventually([&] { return server->simTime_s() > frozen_s + 0.2; }));
}

TEST_F(ServerFixture, StreamedFramesAreTalliedAndRecordedAsSent) {
  startServer();
  PtyClient laser(server->laserPath());
  server->setFrameRecording(SimDevice::Laser, 3);
  scip2::HostParser host;
  laser.write("MD0044072501000\n");
  const auto replies = laserReplies(laser, host, 6);  // the acknowledgement (a reply, not streamed) + 5 scans
  ASSERT_EQ(replies.size(), 6u);
  server->setFrameRecording(SimDevice::Laser, 0);  // stop recording; what was kept stays until taken
  const auto frames = server->takeSentFrames(SimDevice::Laser);
  ASSERT_EQ(frames.size(), 3u);  // the bound
  for (const auto& frame : frames) {
    EXPECT_EQ(frame.fate, FrameFate::Intact);
    scip2::HostParser alone;
    const auto parsed = alone.feed(frame.bytes);
    ASSERT_EQ(parsed.size(), 1u);
    EXPECT_TRUE(scip2::parseScan(parsed[0]).has_value());
  }
  const SimDeviceStats stats = server->stats(SimDevice::Laser);
  EXPECT_GE(stats.frames_streamed, 5u);
  EXPECT_EQ(stats.frames_intact, stats.frames_streamed);
  EXPECT_EQ(stats.frames_corrupted + stats.frames_after_garbage, 0u);
  EXPECT_TRUE(server->takeSentFrames(SimDevice::Laser).empty());  // handed over
}

TEST(SimDeviceServer, RejectsANonPositiveTimeScale) {
  World world;
  SimServerOptions options;
  options.time_scale = 0.0;
  EXPECT_FALSE(SimDeviceServer::start(world, options).has_value());
}

}  // namespace
}  // namespace slamr::sim
