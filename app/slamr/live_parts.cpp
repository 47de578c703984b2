#include "app/slamr/live_parts.h"

#include <map>

#include "app/slamr/closure_input.h"

namespace slamr::cli {

devices::DeviceHubOptions simHubOptions(const sim::SimDeviceServer& server, double time_scale) {
  devices::DeviceHubOptions h;
  h.time_scale = time_scale;
  const auto link = [](const std::string& port, qint32 baud, auto options) {
    options.link.port = QString::fromStdString(port);
    options.link.baud_rate = baud;
    return options;
  };
  devices::HokuyoOptions laser;
  laser.laser_offset = server.laserMount();  // as the workstation takes it from the simulator's greeting
  h.laser = link(server.laserPath(), 115200, laser);
  h.rfid = link(server.rfidPath(), 9600, devices::Id12Options{});
  h.base = link(server.basePath(), 9600, devices::PioneerOptions{});
  return h;
}

TruthAtPoses groundTruthFor(const std::vector<TimedPose>& trajectory, const std::vector<Measurement>& recorded,
                            const std::vector<sim::GroundTruthSample>& truth) {
  std::map<double, double> sensor_by_time;
  for (const Measurement& m : recorded)
    if (const auto* s = std::get_if<LaserScan>(&m)) sensor_by_time[s->time_s] = s->sensor_time_s;
  const OdometryTrack track = truthTrack(truth);
  TruthAtPoses out;
  for (const TimedPose& p : trajectory) {
    const auto it = sensor_by_time.find(p.time_s);
    if (it == sensor_by_time.end()) continue;
    const auto pose = track.poseAt(it->second);
    if (!pose) continue;
    if (!out.map_from_world) out.map_from_world = p.pose * pose->inverse();
    out.poses.push_back({p.time_s, *out.map_from_world * *pose});
  }
  return out;
}

std::vector<TimedPose> timedPoses(const TrajectoryPtr& trajectory) {
  std::vector<TimedPose> out;
  if (!trajectory) return out;
  for (const TrajectoryPoint& p : *trajectory) out.push_back({p.time_s, p.pose});
  return out;
}

}  // namespace slamr::cli
