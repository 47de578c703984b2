#include "app/workstation/session_test_support.h"

#include <string>

#include "core/slam/estimator_factory.h"
#include "tests/support/synthetic_room.h"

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
                       std::function<Result<void>(SessionWriter&, const std::string&)> save_copy) {
  registerRuntimeMetaTypes();
  SlamWorkerConfig config;
  config.map_interval_ms = 50;
  config.view_interval_ms = 50;
  host = std::make_unique<SlamWorkerHost>(&createSlamEstimator, options, config);
  tags = std::make_unique<TagTableModel>();
  SessionControllerOptions session_options;
  session_options.autosave_dir = autosave_dir;
  session_options.snapshot_interval_ms = 100;
  session_options.save_copy = std::move(save_copy);
  sessions = std::make_unique<SessionController>(*host->worker(), *tags, std::move(prompts), LogSink{}, session_options);
  sessions->setSlamOptions(options);
  tap = sessions->measurementTap();
  TagTableModel* model = tags.get();
  QObject::connect(host->worker(), &SlamWorker::landmarksUpdated, model,
                   [model](LandmarksPtr landmarks) { if (landmarks) model->mergeLandmarks(*landmarks); },
                   Qt::QueuedConnection);
  host->start();
}

SessionRig::~SessionRig() {
  sessions.reset();  // joins its rebuild before the worker goes
  host.reset();
}

void SessionRig::feed(const Measurement& measurement) {
  tap(measurement);
  host->worker()->submit(measurement);
}

}  // namespace slamr::testing
