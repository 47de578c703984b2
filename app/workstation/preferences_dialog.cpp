#include "app/workstation/preferences_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QScrollArea>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>

#include <string>

#include "core/runtime/settings_adapter.h"

namespace slamr {
namespace {

constexpr int kDecimals = 4;
constexpr const char* kTranslationContext = "SlamOption";  // the option table's texts (lupdate reads them there)

QString translated(std::string_view english) {
  return QCoreApplication::translate(kTranslationContext, std::string(english).c_str());
}

QString unitOf(const SlamOptionRow& row) { return QString::fromUtf8(row.unit.data(), qsizetype(row.unit.size())); }

QString speedName(double speed) {
  return speed == 0.0 ? PreferencesDialog::tr("As fast as possible") : PreferencesDialog::tr("%1×").arg(speed);
}

}  // namespace

PreferencesDialog::PreferencesDialog(QSettings& settings, std::vector<DeviceChoice> devices, QWidget* parent)
    : QDialog(parent), m_settings(settings), m_devices(std::move(devices)) {
  setWindowTitle(tr("Preferences"));
  m_loaded = loadPreferences(m_settings, m_devices);
  auto* tabs = new QTabWidget;
  tabs->addTab(createSlamPage(), tr("SLAM"));
  tabs->addTab(createDevicesPage(), tr("Devices"));
  tabs->addTab(createGeneralPage(), tr("General"));
  m_problems = new QLabel;
  m_problems->setObjectName(QStringLiteral("preferencesProblems"));
  m_problems->setWordWrap(true);
  m_problems->setStyleSheet(QStringLiteral("color: #b00020"));
  m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(m_buttons, &QDialogButtonBox::accepted, this, &PreferencesDialog::accept);
  connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(tabs);
  layout->addWidget(m_problems);
  layout->addWidget(m_buttons);
  showSlamOptions(m_loaded.slam);
  resize(560, 640);
}

QWidget* PreferencesDialog::createSlamPage() {
  auto* fields_box = new QWidget;
  auto* fields_layout = new QVBoxLayout(fields_box);
  for (const SlamOptionModule module :
       {SlamOptionModule::FrontEnd, SlamOptionModule::Matcher, SlamOptionModule::BackEnd, SlamOptionModule::Tags}) {
    fields_layout->addWidget(createModuleGroup(static_cast<int>(module)));
  }
  fields_layout->addStretch();

  auto* scroll = new QScrollArea;
  scroll->setWidget(fields_box);
  scroll->setWidgetResizable(true);
  auto* restore = new QPushButton(tr("Restore defaults"));
  restore->setObjectName(QStringLiteral("restoreSlamDefaults"));
  restore->setToolTip(tr("Put every SLAM option back to the value docs/algorithm.md measured"));
  connect(restore, &QPushButton::clicked, this, &PreferencesDialog::restoreSlamDefaults);
  auto* note = new QLabel(tr("Changes apply from the next replay, simulation or device session."));
  note->setWordWrap(true);
  auto* page = new QWidget;
  auto* layout = new QVBoxLayout(page);
  layout->addWidget(note);
  layout->addWidget(scroll, 1);
  layout->addWidget(restore, 0, Qt::AlignRight);
  return page;
}

// One group box per module, its options in the table's order.
QWidget* PreferencesDialog::createModuleGroup(int module_index) {
  const auto module = static_cast<SlamOptionModule>(module_index);
  auto* group = new QGroupBox(translated(slamOptionModuleTitle(module)));
  auto* form = new QFormLayout(group);
  for (const SlamOptionRow& row : slamOptionTable()) {
    if (row.module == module) form->addRow(translated(row.label), createEditor(row));
  }
  return group;
}

QWidget* PreferencesDialog::createEditor(const SlamOptionRow& row) {
  QWidget* editor = nullptr;
  switch (slamOptionKind(row)) {
    case SlamOptionKind::Bool: {
      auto* box = new QCheckBox;
      connect(box, &QCheckBox::toggled, this, &PreferencesDialog::updateProblems);
      editor = box;
      break;
    }
    case SlamOptionKind::Int: {
      auto* spin = new QSpinBox;
      spin->setRange(static_cast<int>(row.min), static_cast<int>(row.max));
      connect(spin, &QSpinBox::valueChanged, this, &PreferencesDialog::updateProblems);
      editor = spin;
      break;
    }
    case SlamOptionKind::Double: {
      auto* spin = new QDoubleSpinBox;
      spin->setDecimals(kDecimals);
      spin->setRange(row.min, row.max);
      spin->setSingleStep(row.max <= 10.0 ? 0.01 : 1.0);
      if (!row.unit.empty()) spin->setSuffix(u' ' + unitOf(row));
      connect(spin, &QDoubleSpinBox::valueChanged, this, &PreferencesDialog::updateProblems);
      editor = spin;
      break;
    }
    case SlamOptionKind::Seed: return createSeedEditor(row);
  }
  editor->setToolTip(translated(row.help));
  editor->setObjectName(slamSettingsKey(row));
  m_slam_editors.push_back({&row, editor, 0.0, 0.0});
  return editor;
}

QWidget* PreferencesDialog::createSeedEditor(const SlamOptionRow& row) {
  m_seed = new QLineEdit;
  m_seed->setObjectName(slamSettingsKey(row));
  m_seed->setValidator(new QRegularExpressionValidator(QRegularExpression(QStringLiteral("\\d{1,20}")), m_seed));
  m_seed->setToolTip(translated(row.help));
  connect(m_seed, &QLineEdit::textChanged, this, &PreferencesDialog::updateProblems);
  return m_seed;
}

QWidget* PreferencesDialog::createDevicesPage() {
  auto* page = new QWidget;
  auto* layout = new QVBoxLayout(page);
  auto* note = new QLabel(tr("What the device panels start with; you can still change them there before connecting."));
  note->setWordWrap(true);
  layout->addWidget(note);
  for (std::size_t i = 0; i < m_devices.size(); ++i) {
    const DeviceChoice& device = m_devices[i];
    const DeviceDefaults& loaded = m_loaded.devices[i];
    auto* group = new QGroupBox(device.name);
    auto* form = new QFormLayout(group);
    auto* port = new QLineEdit(loaded.port);
    port->setObjectName(QStringLiteral("devicePort_%1").arg(device.key));
    port->setPlaceholderText(tr("e.g. /dev/ttyACM0"));
    auto* baud = new QComboBox;
    baud->setObjectName(QStringLiteral("deviceBaud_%1").arg(device.key));
    for (int rate : device.baud_rates) baud->addItem(QString::number(rate), rate);
    baud->setCurrentIndex(std::max(0, static_cast<int>(device.baud_rates.indexOf(loaded.baud_rate))));
    form->addRow(tr("Port"), port);
    form->addRow(tr("Baud"), baud);
    layout->addWidget(group);
    m_ports.push_back(port);
    m_bauds.push_back(baud);
  }
  layout->addStretch();
  return page;
}

QWidget* PreferencesDialog::createGeneralPage() {
  auto* page = new QWidget;
  auto* form = new QFormLayout(page);
  m_language = new QComboBox;
  m_language->setObjectName(QStringLiteral("language"));
  m_language->addItem(tr("System default"), QString());
  m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
  m_language->addItem(QStringLiteral("Español"), QStringLiteral("es"));
  m_language->setCurrentIndex(std::max(0, m_language->findData(m_loaded.language)));
  auto* restart = new QLabel(tr("The language changes the next time the workstation starts."));
  restart->setWordWrap(true);
  m_replay_speed = new QComboBox;
  m_replay_speed->setObjectName(QStringLiteral("replaySpeed"));
  for (double speed : kReplaySpeeds) m_replay_speed->addItem(speedName(speed), speed);
  m_replay_speed->setCurrentIndex(std::max(0, m_replay_speed->findData(m_loaded.replay_speed)));
  form->addRow(tr("Language"), m_language);
  form->addRow(QString(), restart);
  form->addRow(tr("Replay speed"), m_replay_speed);
  form->addRow(QString(), new QLabel(tr("The speed a new replay starts at; the replay bar changes it while replaying.")));
  return page;
}

void PreferencesDialog::showSlamOptions(const SlamOptions& options) {
  for (SlamEditor& editor : m_slam_editors) {
    editor.loaded = slamOptionNumber(options, *editor.row);
    if (auto* box = qobject_cast<QCheckBox*>(editor.widget)) box->setChecked(editor.loaded != 0.0);
    if (auto* spin = qobject_cast<QSpinBox*>(editor.widget)) spin->setValue(static_cast<int>(editor.loaded));
    if (auto* spin = qobject_cast<QDoubleSpinBox*>(editor.widget)) spin->setValue(editor.loaded);
    editor.shown = editor.widget->property("value").isValid() ? editor.widget->property("value").toDouble()
                                                                : editor.loaded;
  }
  m_seed->setText(QString::number(options.front_end.matcher.seed));
  updateProblems();
}

SlamOptions PreferencesDialog::slamOptions() const {
  SlamOptions out;
  for (const SlamEditor& editor : m_slam_editors) {
    double value = 0.0;
    if (auto* box = qobject_cast<QCheckBox*>(editor.widget)) value = box->isChecked() ? 1.0 : 0.0;
    if (auto* spin = qobject_cast<QSpinBox*>(editor.widget)) value = spin->value();
    if (auto* spin = qobject_cast<QDoubleSpinBox*>(editor.widget)) value = spin->value();
    setSlamOptionNumber(out, *editor.row, value == editor.shown ? editor.loaded : value);
  }
  bool ok = false;
  const qulonglong seed = m_seed->text().toULongLong(&ok);
  out.front_end.matcher.seed = ok ? seed : m_loaded.slam.front_end.matcher.seed;
  return out;
}

Preferences PreferencesDialog::preferences() const {
  Preferences out;
  out.slam = slamOptions();
  out.language = m_language->currentData().toString();
  out.replay_speed = m_replay_speed->currentData().toDouble();
  for (std::size_t i = 0; i < m_devices.size(); ++i) {
    out.devices.push_back({m_ports[i]->text().trimmed(), m_bauds[i]->currentData().toInt()});
  }
  return out;
}

QStringList PreferencesDialog::problems() const {
  QStringList out = slamOptionProblems(slamOptions());
  bool seed_ok = false;
  m_seed->text().toULongLong(&seed_ok);
  if (!seed_ok) out.prepend(tr("Seed: a whole number from 0 to 18446744073709551615"));
  return out;
}

QWidget* PreferencesDialog::editorFor(const QString& key) const {
  if (m_seed && key == m_seed->objectName()) return m_seed;
  for (const SlamEditor& editor : m_slam_editors) {
    if (key == editor.widget->objectName()) return editor.widget;
  }
  return nullptr;
}

void PreferencesDialog::restoreSlamDefaults() { showSlamOptions(SlamOptions{}); }

void PreferencesDialog::updateProblems() {
  if (!m_seed || !m_buttons) return;  // still being built
  const QStringList found = problems();
  m_problems->setText(found.join(u'\n'));
  m_problems->setVisible(!found.isEmpty());
  m_buttons->button(QDialogButtonBox::Ok)->setEnabled(found.isEmpty());
}

void PreferencesDialog::accept() {
  updateProblems();
  if (!problems().isEmpty()) return;
  savePreferences(m_settings, m_devices, preferences());
  m_settings.sync();
  QDialog::accept();
}

}  // namespace slamr
