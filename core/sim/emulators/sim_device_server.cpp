#include "core/sim/emulators/sim_device_server.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <system_error>
#include <thread>
#include <utility>

#include "core/sim/emulators/fault_injector.h"
#include "core/sim/emulators/ground_truth_log.h"
#include "core/sim/emulators/id12_emulator.h"
#include "core/sim/emulators/pioneer_emulator.h"
#include "core/sim/emulators/pty_port.h"
#include "core/sim/emulators/urg_emulator.h"
#include "core/sim/sim_world_runner.h"

namespace slamr::sim {

namespace {

constexpr std::array<SimDevice, 3> kDevices{SimDevice::Laser, SimDevice::Rfid, SimDevice::Base};

std::size_t index(SimDevice device) { return static_cast<std::size_t>(device); }

SimRunnerOptions runnerOptions(const SimServerOptions& options) {
  SimRunnerOptions r;
  r.robot = robotDriveOptions(options.robot);
  r.rfid.read_range_m = options.rfid_read_range_m;
  r.rfid.repeat_while_in_field = options.rfid_repeat_while_in_field;
  r.seed = options.seed;
  applyNoiseProfile(options.noise, r);
  return r;
}

const FaultOptions& faultsFor(const SimServerOptions& options, SimDevice device) {
  switch (device) {
    case SimDevice::Laser: return options.laser_faults;
    case SimDevice::Rfid: return options.rfid_faults;
    case SimDevice::Base: break;
  }
  return options.base_faults;
}

std::span<const std::uint8_t> asBytes(std::string_view text) {
  return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

std::string_view asText(const p2os::Bytes& bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

}  // namespace

std::string_view deviceName(SimDevice device) {
  switch (device) {
    case SimDevice::Laser: return "laser";
    case SimDevice::Rfid: return "rfid";
    case SimDevice::Base: break;
  }
  return "base";
}

// ---------------------------------------------------------------- Impl

class SimDeviceServer::Impl {
 public:
  Impl(const World& world, const SimServerOptions& options);
  ~Impl();

  Result<void> begin();
  void stop();

  struct Port {
    PtyPort pty;
    bool plugged = false;
    bool connected = false;
    FaultInjector faults{FaultOptions{}, 0};
    SimDeviceStats stats;
    std::size_t record_max = 0;  // streamed frames to keep as sent (tests)
    std::vector<SentFrame> recorded;
  };

  mutable std::mutex m_mutex;  // guards everything below; the loop holds it except while it polls
  SimServerOptions m_options;
  SimWorldRunner m_runner;
  UrgEmulator m_urg;
  Id12Emulator m_id12;
  PioneerEmulator m_pioneer;
  std::array<Port, 3> m_ports;
  std::vector<GroundTruthSample> m_truth;
  GroundTruthLog m_truth_log;
  bool m_running = false;
  bool m_paused = false;

  Result<void> plug(SimDevice device);
  void unplugLocked(SimDevice device);
  Result<void> linkPort(SimDevice device);
  void unlinkPort(SimDevice device);
  std::filesystem::path linkPath(SimDevice device) const;
  void wake();

 private:
  void run();
  void advanceTo(std::chrono::steady_clock::time_point now);
  void dispatch(const SimOutput& output);
  void servePort(SimDevice device);
  void onConnectionChange(SimDevice device, bool connected);
  void resetEmulator(SimDevice device);
  void send(SimDevice device, std::string_view bytes);
  void sendStreamed(SimDevice device, std::string_view frame);
  void log(LogLevel level, const std::string& message) const { logTo(m_options.log, level, message); }

  std::atomic<bool> m_stop{false};
  int m_wake_read = -1;
  int m_wake_write = -1;
  std::thread m_thread;
  std::chrono::steady_clock::time_point m_wall_last;
  double m_sim_debt_s = 0.0;  // sim time owed to the runner, below one microsecond
};

SimDeviceServer::Impl::Impl(const World& world, const SimServerOptions& options)
    : m_options(options),
      m_runner(world, runnerOptions(options)),
      m_urg(UrgEmulatorOptions{.starts_in_scip11 = options.urg_starts_in_scip11}),
      m_pioneer([&] {
        PioneerEmulatorOptions p = pioneerEmulatorOptions(options.robot);
        p.host_drives = !options.drive.has_value();
        return p;
      }()) {
  for (SimDevice d : kDevices)
    m_ports[index(d)].faults = FaultInjector(faultsFor(options, d), options.seed * 31 + index(d) + 1);
  if (options.drive) m_runner.setAutopilot(std::make_unique<DriveFollower>(*options.drive));
  else m_runner.robot().setMotorsEnabled(false);  // until a client opens the base and sends ENABLE
}

SimDeviceServer::Impl::~Impl() { stop(); }

Result<void> SimDeviceServer::Impl::begin() {
  if (!(m_options.time_scale > 0.0) || !std::isfinite(m_options.time_scale))
    return makeError("time scale must be a positive number, got " + std::to_string(m_options.time_scale));
  if (!m_options.ground_truth_path.empty()) {
    auto log_file = GroundTruthLog::create(m_options.ground_truth_path);
    if (!log_file) return std::unexpected(log_file.error());
    m_truth_log = std::move(*log_file);
  }
  if (!m_options.symlink_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(m_options.symlink_dir, ec);
    if (ec) return makeError(m_options.symlink_dir.string() + ": " + ec.message());
  }
  for (SimDevice d : kDevices)
    if (auto plugged = plug(d); !plugged) return plugged;
  int fds[2];
  if (::pipe2(fds, O_NONBLOCK | O_CLOEXEC) != 0) return makeError("pipe2 failed for the wake-up pipe");
  m_wake_read = fds[0];
  m_wake_write = fds[1];
  m_wall_last = std::chrono::steady_clock::now();
  m_running = true;
  m_thread = std::thread([this] { run(); });
  return {};
}

void SimDeviceServer::Impl::stop() {
  m_stop = true;
  wake();
  if (m_thread.joinable()) m_thread.join();
  std::lock_guard lock(m_mutex);
  for (SimDevice d : kDevices)
    if (m_ports[index(d)].plugged) unplugLocked(d);
  m_truth_log.close();
  m_running = false;
  for (int* fd : {&m_wake_read, &m_wake_write}) {
    if (*fd >= 0) ::close(*fd);
    *fd = -1;
  }
}

void SimDeviceServer::Impl::wake() {
  if (m_wake_write < 0) return;
  const char byte = 1;
  [[maybe_unused]] const ssize_t n = ::write(m_wake_write, &byte, 1);  // full pipe: a wake-up is pending
}

std::filesystem::path SimDeviceServer::Impl::linkPath(SimDevice device) const {
  if (m_options.symlink_dir.empty()) return {};
  return m_options.symlink_dir / std::string(deviceName(device));
}

Result<void> SimDeviceServer::Impl::linkPort(SimDevice device) {
  const auto link = linkPath(device);
  if (link.empty()) return {};
  std::error_code ec;
  std::filesystem::remove(link, ec);
  std::filesystem::create_symlink(m_ports[index(device)].pty.slavePath(), link, ec);
  if (ec) return makeError(link.string() + ": " + ec.message());
  return {};
}

void SimDeviceServer::Impl::unlinkPort(SimDevice device) {
  const auto link = linkPath(device);
  std::error_code ec;
  if (!link.empty()) std::filesystem::remove(link, ec);
}

Result<void> SimDeviceServer::Impl::plug(SimDevice device) {
  auto pty = PtyPort::open();
  if (!pty) return makeError(std::string(deviceName(device)) + ": " + pty.error().message);
  Port& port = m_ports[index(device)];
  port.pty = std::move(*pty);
  port.plugged = true;
  port.connected = false;
  resetEmulator(device);
  return linkPort(device);
}

void SimDeviceServer::Impl::unplugLocked(SimDevice device) {
  Port& port = m_ports[index(device)];
  unlinkPort(device);
  port.pty.close();
  if (port.connected) ++port.stats.disconnects;
  port.plugged = false;
  port.connected = false;
  resetEmulator(device);
}

void SimDeviceServer::Impl::resetEmulator(SimDevice device) {
  switch (device) {
    case SimDevice::Laser:
      m_urg.powerUp();
      m_runner.setLaserEnabled(false);
      break;
    case SimDevice::Rfid: m_id12.powerUp(); break;
    case SimDevice::Base: m_pioneer.powerUp(m_runner.robot()); break;
  }
}

void SimDeviceServer::Impl::run() {
  const int timeout_ms = std::max(1, static_cast<int>(std::lround(m_options.loop_period_s * 1000.0)));
  std::vector<pollfd> fds;
  while (!m_stop) {
    fds.clear();
    fds.push_back({m_wake_read, POLLIN, 0});
    {
      std::lock_guard lock(m_mutex);
      // Only ports with a client: a port without one reports POLLHUP at once and would spin the loop.
      for (const Port& port : m_ports)
        if (port.plugged && port.connected) fds.push_back({port.pty.masterFd(), POLLIN, 0});
    }
    ::poll(fds.data(), fds.size(), timeout_ms);
    char drain[64];
    while (::read(m_wake_read, drain, sizeof drain) > 0) {}
    if (m_stop) break;
    std::lock_guard lock(m_mutex);
    advanceTo(std::chrono::steady_clock::now());
    for (SimDevice d : kDevices) servePort(d);
  }
}

void SimDeviceServer::Impl::advanceTo(std::chrono::steady_clock::time_point now) {
  const double wall_s = std::chrono::duration<double>(now - m_wall_last).count();
  m_wall_last = now;
  if (m_paused) return;  // paused wall time is skipped, not owed
  // Sim time only ever moves by the scaled wall interval; outputs carry the runner's own clock.
  m_sim_debt_s += std::min(wall_s, 1.0) * m_options.time_scale;  // a stalled host does not cause a burst
  const std::vector<SimOutput> outputs = m_runner.advance(m_sim_debt_s);
  m_sim_debt_s = 0.0;
  for (const SimOutput& output : outputs) dispatch(output);
  // A drive script that has run to its end leaves the robot to the client (the workstation navigates on).
  if (!m_pioneer.hostDrives() && m_runner.autopilotFinished()) m_pioneer.handOverToHost();
}

void SimDeviceServer::Impl::dispatch(const SimOutput& output) {
  if (const auto* scan = std::get_if<SimScanOutput>(&output)) {
    sendStreamed(SimDevice::Laser, m_urg.onScan(scan->raw));
  } else if (const auto* odometry = std::get_if<SimOdometryOutput>(&output)) {
    m_truth.push_back({odometry->time_s, odometry->true_pose, odometry->stalled});
    m_truth_log.append(odometry->time_s, odometry->true_pose);
    sendStreamed(SimDevice::Base, asText(m_pioneer.onSipCycle(*odometry)));
  } else if (const auto* tag = std::get_if<SimTagOutput>(&output)) {
    sendStreamed(SimDevice::Rfid, m_id12.onTagRead(tag->read));
  }
}

void SimDeviceServer::Impl::servePort(SimDevice device) {
  Port& port = m_ports[index(device)];
  if (!port.plugged) return;
  const bool connected = port.pty.clientConnected();
  if (connected != port.connected) onConnectionChange(device, connected);
  if (!connected) return;
  const std::string in = port.pty.readAvailable();
  if (in.empty()) return;
  port.stats.bytes_in += in.size();
  const double now_s = m_runner.time_s();
  switch (device) {
    case SimDevice::Laser:
      send(device, m_urg.onHostBytes(in, now_s));
      m_runner.setLaserEnabled(m_urg.laserOn());  // no ray casting while nobody measures
      break;
    case SimDevice::Rfid: m_id12.onHostBytes(in); break;
    case SimDevice::Base: send(device, std::string(asText(m_pioneer.onHostBytes(asBytes(in), m_runner.robot()))));
  }
}

void SimDeviceServer::Impl::onConnectionChange(SimDevice device, bool connected) {
  Port& port = m_ports[index(device)];
  port.connected = connected;
  ++(connected ? port.stats.connects : port.stats.disconnects);
  // Either way the device starts over: a new client gets a fresh handshake, and a base whose client
  // vanished stops at once rather than waiting for the watchdog.
  resetEmulator(device);
  log(LogLevel::Info, std::string(deviceName(device)) + (connected ? ": client connected on " : ": client left ") +
                          port.pty.slavePath());
}

void SimDeviceServer::Impl::send(SimDevice device, std::string_view bytes) {
  if (bytes.empty()) return;
  Port& port = m_ports[index(device)];
  if (!port.plugged || !port.connected) {
    port.stats.bytes_dropped += bytes.size();
    return;
  }
  const std::string out = port.faults.apply(bytes);
  const std::size_t written = port.pty.write(out);
  port.stats.bytes_out += written;
  port.stats.bytes_dropped += out.size() - written;
}

// A streamed frame is also tallied by its fate, so tests can compare with what the driver decoded.
void SimDeviceServer::Impl::sendStreamed(SimDevice device, std::string_view frame) {
  Port& port = m_ports[index(device)];
  if (frame.empty()) return;
  if (!port.plugged || !port.connected) {
    port.stats.bytes_dropped += frame.size();
    return;
  }
  const std::string out = port.faults.apply(frame);
  const FrameFate fate = port.faults.lastFate();
  ++port.stats.frames_streamed;
  switch (fate) {
    case FrameFate::Intact: ++port.stats.frames_intact; break;
    case FrameFate::AfterGarbage: ++port.stats.frames_after_garbage; break;
    case FrameFate::Corrupted: ++port.stats.frames_corrupted; break;
  }
  if (port.recorded.size() < port.record_max) port.recorded.push_back({fate, out});
  const std::size_t written = port.pty.write(out);
  port.stats.bytes_out += written;
  port.stats.bytes_dropped += out.size() - written;
}

// ---------------------------------------------------------------- SimDeviceServer

Result<std::unique_ptr<SimDeviceServer>> SimDeviceServer::start(const World& world, const SimServerOptions& options) {
  auto impl = std::make_unique<Impl>(world, options);
  if (auto started = impl->begin(); !started) {
    impl->stop();
    return std::unexpected(started.error());
  }
  return std::unique_ptr<SimDeviceServer>(new SimDeviceServer(std::move(impl)));
}

SimDeviceServer::SimDeviceServer(std::unique_ptr<Impl> impl) : m_impl(std::move(impl)) {}

SimDeviceServer::~SimDeviceServer() { stop(); }

void SimDeviceServer::stop() {
  if (m_impl) m_impl->stop();
}

bool SimDeviceServer::running() const {
  std::lock_guard lock(m_impl->m_mutex);
  return m_impl->m_running;
}

std::string SimDeviceServer::path(SimDevice device) const {
  std::lock_guard lock(m_impl->m_mutex);
  const auto& port = m_impl->m_ports[index(device)];
  return port.plugged ? port.pty.slavePath() : std::string();
}

std::filesystem::path SimDeviceServer::symlinkPath(SimDevice device) const { return m_impl->linkPath(device); }

double SimDeviceServer::simTime_s() const {
  std::lock_guard lock(m_impl->m_mutex);
  return m_impl->m_runner.time_s();
}

Pose2D SimDeviceServer::laserMount() const {
  std::lock_guard lock(m_impl->m_mutex);
  return m_impl->m_runner.options().laser.mount;
}

bool SimDeviceServer::driveFinished() const {
  std::lock_guard lock(m_impl->m_mutex);
  return m_impl->m_runner.autopilotFinished();
}

Pose2D SimDeviceServer::truePose() const {
  std::lock_guard lock(m_impl->m_mutex);
  return m_impl->m_runner.robot().truePose();
}

std::vector<GroundTruthSample> SimDeviceServer::groundTruth() const {
  std::lock_guard lock(m_impl->m_mutex);
  return m_impl->m_truth;
}

SimDeviceStats SimDeviceServer::stats(SimDevice device) const {
  std::lock_guard lock(m_impl->m_mutex);
  const auto& port = m_impl->m_ports[index(device)];
  SimDeviceStats s = port.stats;
  s.bytes_corrupted = port.faults.corruptedBytes();
  s.garbage_bytes = port.faults.garbageBytes();
  return s;
}

void SimDeviceServer::setFaults(SimDevice device, const FaultOptions& faults) {
  std::lock_guard lock(m_impl->m_mutex);
  m_impl->m_ports[index(device)].faults.setOptions(faults);
}

Result<void> SimDeviceServer::unplug(SimDevice device) {
  {
    std::lock_guard lock(m_impl->m_mutex);
    if (!m_impl->m_running) return makeError("simulator stopped");
    if (!m_impl->m_ports[index(device)].plugged)
      return makeError(std::string(deviceName(device)) + " is already unplugged");
    m_impl->unplugLocked(device);
  }
  m_impl->wake();
  return {};
}

Result<void> SimDeviceServer::replug(SimDevice device) {
  {
    std::lock_guard lock(m_impl->m_mutex);
    if (!m_impl->m_running) return makeError("simulator stopped");
    auto& port = m_impl->m_ports[index(device)];
    if (port.plugged) return makeError(std::string(deviceName(device)) + " is plugged in");
    if (auto plugged = m_impl->plug(device); !plugged) return plugged;
    ++port.stats.replugs;
  }
  m_impl->wake();
  return {};
}

void SimDeviceServer::setPaused(bool paused) {
  std::lock_guard lock(m_impl->m_mutex);
  m_impl->m_paused = paused;
}

void SimDeviceServer::setFrameRecording(SimDevice device, std::size_t max_frames) {
  std::lock_guard lock(m_impl->m_mutex);
  m_impl->m_ports[index(device)].record_max = max_frames;
}

std::vector<SentFrame> SimDeviceServer::takeSentFrames(SimDevice device) {
  std::lock_guard lock(m_impl->m_mutex);
  return std::exchange(m_impl->m_ports[index(device)].recorded, {});
}

bool SimDeviceServer::plugged(SimDevice device) const {
  std::lock_guard lock(m_impl->m_mutex);
  return m_impl->m_ports[index(device)].plugged;
}

}  // namespace slamr::sim
