#include "widgets/replay_bar.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QSlider>
#include <QStyle>

#include <algorithm>
#include <cmath>

#include "widgets/time_text.h"

namespace slamr {
namespace {
constexpr int kSliderSteps_per_s = 10;  // the slider counts tenths of a second of log time
constexpr double kSpeeds[] = {0.0, 1.0, 2.0, 5.0, 20.0};
}  // namespace

ReplayBar::ReplayBar(QWidget* parent) : QToolBar(parent) {
  setWindowTitle(tr("Replay"));
  setObjectName(QStringLiteral("replayBar"));
  m_play_pause = addAction(QString());
  m_play_pause->setObjectName(QStringLiteral("replayPlayPause"));
  connect(m_play_pause, &QAction::triggered, this, [this] {
    setPaused(!m_paused);
    emit pauseToggled(m_paused);
  });

  m_speed = new QComboBox;
  m_speed->setObjectName(QStringLiteral("replaySpeed"));
  m_speed->setToolTip(tr("Replay speed, in multiples of the log's own time"));
  for (double speed : kSpeeds) {
    m_speed->addItem(speed == 0.0 ? tr("As fast as possible") : tr("%1×").arg(speed), speed);
  }
  connect(m_speed, &QComboBox::activated, this, [this] { emit speedChosen(speed()); });
  addWidget(m_speed);

  m_slider = new QSlider(Qt::Horizontal);
  m_slider->setObjectName(QStringLiteral("replaySeek"));
  m_slider->setToolTip(tr("Drag to seek: the map is rebuilt from the start of the log up to there"));
  m_slider->setMinimumWidth(240);
  connect(m_slider, &QSlider::sliderReleased, this, &ReplayBar::requestSeek);
  // A click on the track or a key moves by a step without a release; seek once the value has moved.
  connect(m_slider, &QSlider::actionTriggered, this, [this](int action) {
    if (action != QAbstractSlider::SliderMove && !m_slider->isSliderDown()) {
      QMetaObject::invokeMethod(this, &ReplayBar::requestSeek, Qt::QueuedConnection);
    }
  });
  connect(m_slider, &QSlider::sliderMoved, this, [this](int value) {
    m_time->setText(QStringLiteral("%1 / %2").arg(durationText(double(value) / kSliderSteps_per_s),
                                                  durationText(m_duration_s)));
  });
  addWidget(m_slider);

  m_time = new QLabel;
  m_time->setObjectName(QStringLiteral("replayTime"));
  addWidget(m_time);
  reset();
  setPaused(false);
}

double ReplayBar::speed() const { return m_speed->currentData().toDouble(); }

QString ReplayBar::timeText() const { return m_time->text(); }

void ReplayBar::setPaused(bool paused) {
  m_paused = paused;
  m_play_pause->setText(paused ? tr("Play") : tr("Pause"));
  m_play_pause->setToolTip(paused ? tr("Go on replaying") : tr("Hold the replay where it is"));
  m_play_pause->setIcon(style()->standardIcon(paused ? QStyle::SP_MediaPlay : QStyle::SP_MediaPause));
}

void ReplayBar::setSpeed(double speed) {
  int best = 0;
  for (int i = 1; i < m_speed->count(); ++i) {
    if (std::abs(m_speed->itemData(i).toDouble() - speed) < std::abs(m_speed->itemData(best).toDouble() - speed)) {
      best = i;
    }
  }
  m_speed->setCurrentIndex(best);
}

void ReplayBar::setDuration(double duration_s) {
  m_duration_s = std::max(0.0, duration_s);
  m_slider->setRange(0, static_cast<int>(std::lround(m_duration_s * kSliderSteps_per_s)));
  m_slider->setEnabled(m_duration_s > 0.0);
  setPosition(m_position_s);
}

void ReplayBar::setPosition(double elapsed_s) {
  m_position_s = std::max(0.0, elapsed_s);
  if (!m_slider->isSliderDown()) m_slider->setValue(static_cast<int>(std::lround(m_position_s * kSliderSteps_per_s)));
  updateTimeLabel();
}

void ReplayBar::reset() {
  m_position_s = 0.0;
  setDuration(0.0);
}

void ReplayBar::requestSeek() {
  if (m_duration_s <= 0.0) return;
  emit seekRequested(double(m_slider->value()) / kSliderSteps_per_s);
}

void ReplayBar::updateTimeLabel() {
  const QString total = m_duration_s > 0.0 ? durationText(m_duration_s) : QStringLiteral("…");
  m_time->setText(QStringLiteral("%1 / %2").arg(durationText(m_position_s), total));
}

}  // namespace slamr
