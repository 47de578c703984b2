#include "app/workstation/testing/session_test_support.h"

#include <string>

#include "core/slam/estimator_factory.h"
#include "core/slam/testing/synthetic_room.h"

namespace slamr::testing {

Measurement roomMeasurement(int i) {
  const int step = i / 3;
  const double t = 10.0 + 0.1 * step;
  const Pose2D pose{-1.0 + 0.02 * step, 0.2 + 0.005 * step, 0.01 * step};
  switch (i % 3) {
    case 0: return OdometryReading{t, pose, 0.2, 0.1};
    case 1: return scanFrom(syntheticRoom(), pose, t + 0.01, pose);
    default: return TagRead{t + 0.02, "TAG" + std::to_string(step % 4), step % 5 != 0};
  }
}

std::vector<Measurement> roomStream(int count) {
  std::vector<Measurement> stream;
  for (int i = 0; i < count; ++i) stream.push_back(roomMeasurement(i));
  return stream;
}

SessionRig::SessionRig(const QString& autosave_dir, SessionPrompts prompts, const SlamOptions& options,
                       std::function<Result<void>(SessionWriter&, const std::string&)> save_copy)
    : settings(autosave_dir + QStringLiteral(".settings.ini"), QSettings::IniFormat) {
  WorkstationOptions app_options;
  app_options.slam = options;
  app_options.worker.map_interval_ms = 50;
  app_options.worker.view_interval_ms = 50;
  app_options.session.autosave_dir = autosave_dir;
  app_options.session.snapshot_interval_ms = 100;
  app_options.session.save_copy = std::move(save_copy);
  app = std::make_unique<Workstation>(settings, std::move(prompts), std::move(app_options));
  host = &app->host();
  tags = app->tags();
  sessions = app->sessions();
  tap = sessions->measurementTap();
  host->start();
}

SessionRig::~SessionRig() = default;  // the Workstation joins the session's rebuild before the worker goes

void SessionRig::feed(const Measurement& measurement) {
  tap(measurement);
  host->worker()->submit(measurement);
}

}  // namespace slamr::testing
