#pragma once
// The simulated robot on three pseudo-terminals: a Hokuyo URG-04LX (SCIP 2.0), an ID-12 RFID reader and a
// Pioneer 3 base (ARCOS/P2OS), each speaking its real wire protocol, so the real drivers (and vendor
// clients such as urg_library or ARIA) connect to /dev/pts/N as to the hardware. One thread runs a
// poll() loop that advances the world in sim time and feeds the device emulators. POSIX only, no Qt.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/log_sink.h"
#include "core/common/pose2d.h"
#include "core/common/result.h"
#include "core/sim/drive_script.h"
#include "core/sim/emulators/frame_fate.h"
#include "core/sim/emulators/robot_model.h"
#include "core/sim/noise_profile.h"
#include "core/sim/world.h"

namespace slamr::sim {

enum class SimDevice { Laser, Rfid, Base };

// Test hooks that damage a device's outgoing stream so the drivers' resynchronisation can be exercised.
struct FaultOptions {
  double corrupt_fraction = 0.0;          // each outgoing byte is replaced by a random one with this chance
  double garbage_probability = 0.0;       // each write is preceded by a burst of random bytes with this chance
  std::size_t garbage_burst_max_bytes = 16;
  bool operator==(const FaultOptions&) const = default;
};

struct SimServerOptions {
  double time_scale = 1.0;   // sim seconds per wall second: 1 = real time, 10 = ten times faster
  std::uint64_t seed = 1;
  NoiseProfile noise = NoiseProfile::Ideal;  // the sensor and odometry noise (noise_profile.h)
  RobotModel robot = RobotModel::P3AT;
  double rfid_read_range_m = 0.12;         // ID-12LA with an ISO card
  bool rfid_repeat_while_in_field = false;  // firmware that re-sends a tag every 0.5 s while it stays in the field
  std::filesystem::path symlink_dir;       // non-empty: stable links <dir>/laser, <dir>/rfid, <dir>/base
  std::filesystem::path ground_truth_path; // non-empty: true pose at every SIP, "time_s x y theta" text
  std::optional<DriveScript> drive;        // an autopilot that drives the robot (host motion commands lose)
  bool urg_starts_in_scip11 = false;       // old URG firmware: needs "SCIP2.0" after power-up
  FaultOptions laser_faults, rfid_faults, base_faults;
  double loop_period_s = 0.005;            // wall time between two advances of the world at most
  LogSink log;  // called from the server thread with its lock held: must not call back into the server
};

// Byte counts per device, for tests and the `slamr sim` summary.
struct SimDeviceStats {
  std::uint64_t bytes_in = 0;         // read from the client
  std::uint64_t bytes_out = 0;        // written to the client (garbage included)
  std::uint64_t bytes_dropped = 0;    // not written: no client connected, or the client does not read
  std::uint64_t bytes_corrupted = 0;  // replaced by fault injection
  std::uint64_t garbage_bytes = 0;    // inserted by fault injection
  std::uint64_t connects = 0;         // times a client opened the port
  std::uint64_t disconnects = 0;      // times the last client closed it
  std::uint64_t replugs = 0;          // unplug + replug cycles
  // Streamed frames (scans, SIPs, tag frames; not handshake replies) by what fault injection did to them.
  std::uint64_t frames_streamed = 0;
  std::uint64_t frames_intact = 0;         // unchanged, nothing in front
  std::uint64_t frames_after_garbage = 0;  // unchanged, garbage just before
  std::uint64_t frames_corrupted = 0;      // one byte or more changed
};

// One streamed frame as it went out (garbage included), kept while frame recording is on.
struct SentFrame {
  FrameFate fate = FrameFate::Intact;
  std::string bytes;
};

struct GroundTruthSample {
  double time_s = 0.0;
  Pose2D pose;
  bool stalled = false;  // the robot pushed against a surface in this cycle (a contact)
};

class SimDeviceServer {
 public:
  // Opens the three ptys (raw mode), makes the symlinks and starts the server thread.
  static Result<std::unique_ptr<SimDeviceServer>> start(const World& world, const SimServerOptions& options);
  ~SimDeviceServer();
  SimDeviceServer(const SimDeviceServer&) = delete;
  SimDeviceServer& operator=(const SimDeviceServer&) = delete;

  // The slave paths (/dev/pts/N). They change after an unplug/replug; the symlinks keep their names.
  std::string laserPath() const { return path(SimDevice::Laser); }
  std::string rfidPath() const { return path(SimDevice::Rfid); }
  std::string basePath() const { return path(SimDevice::Base); }
  std::string path(SimDevice device) const;  // empty while unplugged
  // <symlink_dir>/laser etc.; empty without symlink_dir.
  std::filesystem::path symlinkPath(SimDevice device) const;

  // Stops the thread and closes the ptys; the symlinks are removed. Idempotent; the destructor calls it.
  void stop();
  bool running() const;

  double simTime_s() const;
  Pose2D truePose() const;
  // The drive script has run to its end (always true without one).
  bool driveFinished() const;
  // Where the simulated URG sits on the robot: a client must map with this mount, or every turn moves the laser
  // sideways by the lever arm (16 cm ahead of the centre on the P3-AT: 3 cm a scan in a 2 rad/s turn).
  Pose2D laserMount() const;
  // Every true pose logged so far (one per SIP cycle, 10 Hz sim time).
  std::vector<GroundTruthSample> groundTruth() const;
  SimDeviceStats stats(SimDevice device) const;

  // ---- Fault injection (tests).
  void setFaults(SimDevice device, const FaultOptions& faults);
  // Closes the device's pty pair: its /dev/pts path disappears (clients get EOF/EIO) and the symlink goes.
  Result<void> unplug(SimDevice device);
  // Opens a new pty pair for an unplugged device (the number may differ) and restores the symlink; the
  // emulator starts from power-up.
  Result<void> replug(SimDevice device);
  bool plugged(SimDevice device) const;
  // Freezes sim time: no scans, SIPs or tag reads are produced (host commands are still answered), so a
  // test can let the drivers drain the ptys and compare counters at a quiet moment.
  void setPaused(bool paused);
  // Keeps every streamed frame of the device as sent (up to `max_frames`), for tests that decode each
  // one on its own; takeSentFrames() hands them over and empties the record.
  void setFrameRecording(SimDevice device, std::size_t max_frames);
  std::vector<SentFrame> takeSentFrames(SimDevice device);

  class Impl;  // the loop and its state (sim_device_server.cpp)

 private:
  explicit SimDeviceServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> m_impl;
};

std::string_view deviceName(SimDevice device);  // "laser", "rfid", "base"

}  // namespace slamr::sim
