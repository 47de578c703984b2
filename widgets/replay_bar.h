#pragma once
// The replay controls, a tool bar shown while a log or session replays: play/pause, speed (as fast
// as possible, 1×, 2×, 5×, 20×), and a seek slider with elapsed / total log time. It only emits
// requests; whoever owns the replay answers with setPosition(), setDuration() and setPaused().
#include <QToolBar>

class QAction;
class QComboBox;
class QLabel;
class QSlider;

namespace slamr {

class ReplayBar : public QToolBar {
  Q_OBJECT

 public:
  explicit ReplayBar(QWidget* parent = nullptr);

  bool isPaused() const { return m_paused; }
  double speed() const;
  double duration_s() const { return m_duration_s; }
  double position_s() const { return m_position_s; }
  QString timeText() const;  // "0:42 / 3:10"
  QSlider* slider() const { return m_slider; }

 public slots:
  void setPaused(bool paused);
  void setSpeed(double speed);           // the nearest offered speed
  void setDuration(double duration_s);   // 0 = not known yet: seeking waits for it
  void setPosition(double elapsed_s);    // ignored while the user drags the slider
  void reset();                          // a new replay: position 0, length unknown

 signals:
  void pauseToggled(bool paused);
  void speedChosen(double speed);
  void seekRequested(double target_s);

 private:
  void requestSeek();
  void updateTimeLabel();

  QAction* m_play_pause = nullptr;
  QComboBox* m_speed = nullptr;
  QSlider* m_slider = nullptr;
  QLabel* m_time = nullptr;
  bool m_paused = false;
  double m_duration_s = 0.0;
  double m_position_s = 0.0;
};

}  // namespace slamr
