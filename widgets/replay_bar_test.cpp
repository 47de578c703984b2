// The replay bar: play/pause, speed and seek requests, and the elapsed / total label.
#include <QAction>
#include <QComboBox>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>

#include "widgets/replay_bar.h"

namespace slamr {

class ReplayBarTest : public QObject {
  Q_OBJECT

 private slots:
  void playPauseTogglesAndAsks() {
    ReplayBar bar;
    QSignalSpy toggled(&bar, &ReplayBar::pauseToggled);
    auto* action = bar.findChild<QAction*>("replayPlayPause");
    QVERIFY(action);
    QVERIFY(!bar.isPaused());
    const QString pause_text = action->text();
    action->trigger();
    QCOMPARE(toggled.count(), 1);
    QCOMPARE(toggled.at(0).at(0).toBool(), true);
    QVERIFY(bar.isPaused());
    QVERIFY(action->text() != pause_text);
    action->trigger();
    QCOMPARE(toggled.at(1).at(0).toBool(), false);
  }

  void speedChoicesAndNearestSpeed() {
    ReplayBar bar;
    QSignalSpy chosen(&bar, &ReplayBar::speedChosen);
    auto* combo = bar.findChild<QComboBox*>("replaySpeed");
    QVERIFY(combo);
    QCOMPARE(combo->count(), 5);
    bar.setSpeed(4.0);
    QCOMPARE(bar.speed(), 5.0);
    bar.setSpeed(0.0);
    QCOMPARE(bar.speed(), 0.0);
    QCOMPARE(chosen.count(), 0);  // setting it from outside asks nothing
    combo->setCurrentIndex(4);  // as a user choosing the last entry
    emit combo->activated(4);
    QCOMPARE(chosen.count(), 1);
    QCOMPARE(chosen.at(0).at(0).toDouble(), 20.0);
  }

  void sliderShowsTimeAndSeeks() {
    ReplayBar bar;
    QSignalSpy seek(&bar, &ReplayBar::seekRequested);
    QSlider* slider = bar.slider();
    QVERIFY(!slider->isEnabled());  // the length is not known yet
    QCOMPARE(bar.timeText(), QStringLiteral("0:00 / …"));
    bar.setDuration(190.0);
    QVERIFY(slider->isEnabled());
    bar.setPosition(42.3);
    QCOMPARE(bar.timeText(), QStringLiteral("0:42 / 3:10"));
    QCOMPARE(slider->value(), 423);

    slider->setSliderDown(true);  // the user drags: the replay's position does not fight the hand
    slider->setSliderPosition(950);
    bar.setPosition(43.0);
    QCOMPARE(slider->value(), 950);
    slider->setSliderDown(false);  // released
    QCOMPARE(seek.count(), 1);
    QCOMPARE(seek.at(0).at(0).toDouble(), 95.0);

    bar.reset();
    QVERIFY(!slider->isEnabled());
    QCOMPARE(bar.timeText(), QStringLiteral("0:00 / …"));
  }
};

}  // namespace slamr

QTEST_MAIN(slamr::ReplayBarTest)
#include "replay_bar_test.moc"
