#pragma once
// Edit ▸ Preferences: a "SLAM" page generated from the option table (core/types/slam_option_table.h: one
// editor per option with its range, unit and help, grouped by module; Restore defaults), a "Devices" page (default port
// and baud rate per device) and a "General" page (language, default replay speed). OK stays disabled while anything is
// invalid; accepting writes QSettings. New SLAM options reach the worker at the next run or reset.
#include <QDialog>

#include <vector>

#include "app/workstation/preferences.h"

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QSettings;

namespace slamr {

struct SlamOptionRow;

class PreferencesDialog : public QDialog {
  Q_OBJECT

 public:
  PreferencesDialog(QSettings& settings, std::vector<DeviceChoice> devices, QWidget* parent = nullptr);

  // What the pages show now (valid or not).
  Preferences preferences() const;
  // Why OK is disabled; empty when the preferences can be accepted.
  QStringList problems() const;
  // The editor of a SLAM option, by settings key ("slam/resolution_m"); for tests and focus.
  QWidget* editorFor(const QString& key) const;

 public slots:
  void restoreSlamDefaults();
  void accept() override;  // refused (the dialog stays open) while problems() is not empty

 private:
  // One SLAM option's editor and the value it was loaded with, so an untouched value is kept
  // exactly rather than rounded to the spin box's decimals.
  struct SlamEditor {
    const SlamOptionRow* row = nullptr;
    QWidget* widget = nullptr;
    double loaded = 0.0;
    double shown = 0.0;
  };

  QWidget* createSlamPage();
  QWidget* createDevicesPage();
  QWidget* createGeneralPage();
  QWidget* createModuleGroup(int module);
  QWidget* createEditor(const SlamOptionRow& row);
  QWidget* createSeedEditor(const SlamOptionRow& row);
  void showSlamOptions(const SlamOptions& options);
  SlamOptions slamOptions() const;
  void updateProblems();

  QSettings& m_settings;
  std::vector<DeviceChoice> m_devices;
  Preferences m_loaded;
  std::vector<SlamEditor> m_slam_editors;
  QLineEdit* m_seed = nullptr;  // the seed's editor: any 64-bit number, more than a spin box holds
  std::vector<QLineEdit*> m_ports;
  std::vector<QComboBox*> m_bauds;
  QComboBox* m_language = nullptr;
  QComboBox* m_replay_speed = nullptr;
  QLabel* m_problems = nullptr;
  QDialogButtonBox* m_buttons = nullptr;
};

}  // namespace slamr
