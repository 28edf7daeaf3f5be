#include "wltcl/ui/window/settings_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "wltcl/ui/window/language.h"

namespace wltcl::ui {
namespace {

QDoubleSpinBox* degrees(double value, double low, double high, const QString& suffix) {
    auto* box = new QDoubleSpinBox;
    box->setRange(low, high);
    box->setDecimals(1);
    box->setSuffix(suffix);
    box->setValue(value);
    return box;
}

QSpinBox* port(int value) {
    auto* box = new QSpinBox;
    box->setRange(1, 65535);
    box->setValue(value);
    return box;
}

}  // namespace

SettingsDialog::SettingsDialog(const AppSettings& s, QWidget* parent) : QDialog(parent), original_(s) {
    setWindowTitle(tr("Settings"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(devicesGroup(s));
    layout->addWidget(sweepGroup(s));
    layout->addWidget(resultsGroup(s));
    auto* general = new QFormLayout;
    language_ = new QComboBox;
    for (const QString& code : availableLanguages()) language_->addItem(code == QLatin1String("zh_CN") ? QStringLiteral("简体中文") : QStringLiteral("English"), code);
    language_->setCurrentIndex(std::max(0, language_->findData(s.language)));
    general->addRow(tr("Language (at the next start)"), language_);
    units_ = new QComboBox;
    units_->addItem(tr("millimetres"));
    units_->addItem(tr("metres"));
    units_->setCurrentIndex(s.metres ? 1 : 0);
    general->addRow(tr("Corners shown in"), units_);
    layout->addLayout(general);
    problem_ = new QLabel;
    problem_->setStyleSheet(QStringLiteral("color: #b00020"));
    problem_->setWordWrap(true);
    layout->addWidget(problem_);
    buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons_);
    for (QRadioButton* button : {simulated_, real_, none_}) connect(button, &QRadioButton::toggled, this, &SettingsDialog::validate);
    connect(plcAddress_, &QLineEdit::textChanged, this, &SettingsDialog::validate);
    connect(parametersFile_, &QLineEdit::textChanged, this, &SettingsDialog::validate);
    for (QDoubleSpinBox* box : {sweepStart_, sweepEnd_, sweepSpeed_})
        connect(box, &QDoubleSpinBox::valueChanged, this, &SettingsDialog::validate);
    connect(resultTarget_, &QComboBox::currentIndexChanged, this, &SettingsDialog::validate);
    validate();
}

QWidget* SettingsDialog::devicesGroup(const AppSettings& s) {
    auto* group = new QGroupBox(tr("Devices"));
    auto* form = new QFormLayout(group);
    simulated_ = new QRadioButton(tr("Simulated loading bay (no hardware)"));
    real_ = new QRadioButton(tr("LiDAR and platform PLC on the network"));
    none_ = new QRadioButton(tr("None (open clouds only)"));
    (s.devices == AppSettings::Devices::Real ? real_ : s.devices == AppSettings::Devices::None ? none_ : simulated_)->setChecked(true);
    form->addRow(simulated_);
    form->addRow(real_);
    form->addRow(none_);
    plcAddress_ = new QLineEdit(s.plcAddress);
    plcAddress_->setPlaceholderText(QStringLiteral("192.168.0.10:502"));
    form->addRow(tr("PLC address"), plcAddress_);
    lidarPort_ = port(s.lidarPort);
    form->addRow(tr("LiDAR UDP port"), lidarPort_);
    lidarAddress_ = new QLineEdit(s.lidarAddress);
    lidarAddress_->setPlaceholderText(tr("any sender (e.g. 192.168.198.2)"));
    lidarAddress_->setToolTip(tr("Only packets from this address feed a sweep, so no other host can inject points"));
    form->addRow(tr("LiDAR address"), lidarAddress_);
    seed_ = new QSpinBox;
    seed_->setRange(1, 1'000'000);
    seed_->setValue(static_cast<int>(s.simulatedSeed));
    form->addRow(tr("Simulated truck"), seed_);
    auto* site = new QHBoxLayout;
    siteFile_ = new QLineEdit(s.siteFile);
    auto* browse = new QPushButton(tr("Browse..."));
    connect(browse, &QPushButton::clicked, this, &SettingsDialog::chooseSiteFile);
    site->addWidget(siteFile_);
    site->addWidget(browse);
    form->addRow(tr("Site file"), site);
    auto* parameters = new QHBoxLayout;
    parametersFile_ = new QLineEdit(s.parametersFile);
    parametersFile_->setPlaceholderText(tr("defaults"));
    auto* browseParameters = new QPushButton(tr("Browse..."));
    connect(browseParameters, &QPushButton::clicked, this, &SettingsDialog::chooseParametersFile);
    parameters->addWidget(parametersFile_);
    parameters->addWidget(browseParameters);
    form->addRow(tr("Locator parameters"), parameters);
    return group;
}

QWidget* SettingsDialog::sweepGroup(const AppSettings& s) {
    auto* group = new QGroupBox(tr("Sweep (real devices)"));
    auto* form = new QFormLayout(group);
    sweepStart_ = degrees(s.sweepStartDegrees, -5.0, 365.0, QStringLiteral(" °"));
    sweepEnd_ = degrees(s.sweepEndDegrees, -5.0, 365.0, QStringLiteral(" °"));
    sweepSpeed_ = degrees(s.sweepSpeedDegreesPerSecond, 0.5, 90.0, QStringLiteral(" °/s"));
    form->addRow(tr("Start angle"), sweepStart_);
    form->addRow(tr("End angle"), sweepEnd_);
    form->addRow(tr("Speed"), sweepSpeed_);
    sweepDensity_ = new QComboBox;
    sweepDensity_->setObjectName(QStringLiteral("sweepDensity"));
    sweepDensity_->addItem(tr("Fine: 6 cm between scan lines at the parking area's far corner"), QStringLiteral("fine"));
    sweepDensity_->addItem(tr("Fast: 8 cm, quicker; about one truck in ten is withheld instead"), QStringLiteral("fast"));
    sweepDensity_->addItem(tr("Fixed: always the speed above"), QStringLiteral("fixed"));
    sweepDensity_->setCurrentIndex(std::max(0, sweepDensity_->findData(s.sweepDensity)));
    sweepDensity_->setToolTip(tr("With a site, Locate truck sweeps only the angles that see the parking area, at the "
                                 "fastest speed that keeps this spacing (docs/benchmarks.md, line spacing)."));
    form->addRow(tr("Locate truck sweep"), sweepDensity_);
    return group;
}

QWidget* SettingsDialog::resultsGroup(const AppSettings& s) {
    auto* group = new QGroupBox(tr("Results for the robot"));
    auto* form = new QFormLayout(group);
    resultTarget_ = new QComboBox;
    resultTarget_->addItem(tr("Write into the PLC's result block"));
    resultTarget_->addItem(tr("Serve on our own Modbus TCP server"));
    resultTarget_->setCurrentIndex(s.resultTarget == AppSettings::ResultTarget::OwnServer ? 1 : 0);
    form->addRow(tr("Destination"), resultTarget_);
    serverAddress_ = new QLineEdit(s.resultServerAddress);
    form->addRow(tr("Server address"), serverAddress_);
    serverPort_ = port(s.resultServerPort);
    form->addRow(tr("Server port"), serverPort_);
    return group;
}

void SettingsDialog::chooseSiteFile() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Site file"), siteFile_->text(), tr("Site files (*.json)"));
    if (!path.isEmpty()) siteFile_->setText(path);
}

void SettingsDialog::chooseParametersFile() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Locator parameters"), parametersFile_->text(), tr("Parameter files (*.json)"));
    if (!path.isEmpty()) parametersFile_->setText(path);
}

AppSettings SettingsDialog::settings() const {
    AppSettings s = original_;
    s.devices = real_->isChecked() ? AppSettings::Devices::Real : none_->isChecked() ? AppSettings::Devices::None : AppSettings::Devices::Simulated;
    s.plcAddress = plcAddress_->text().trimmed();
    s.lidarPort = static_cast<quint16>(lidarPort_->value());
    s.lidarAddress = lidarAddress_->text().trimmed();
    s.simulatedSeed = static_cast<std::uint64_t>(seed_->value());
    s.siteFile = siteFile_->text().trimmed();
    s.parametersFile = parametersFile_->text().trimmed();
    s.sweepStartDegrees = sweepStart_->value();
    s.sweepEndDegrees = sweepEnd_->value();
    s.sweepSpeedDegreesPerSecond = sweepSpeed_->value();
    s.sweepDensity = sweepDensity_->currentData().toString();
    s.resultTarget = resultTarget_->currentIndex() == 1 ? AppSettings::ResultTarget::OwnServer : AppSettings::ResultTarget::Plc;
    s.resultServerAddress = serverAddress_->text().trimmed();
    s.resultServerPort = static_cast<quint16>(serverPort_->value());
    s.language = language_->currentData().toString();
    s.metres = units_->currentIndex() == 1;
    return s;
}

QString SettingsDialog::problemText() const { return problem_->text(); }

bool SettingsDialog::acceptable() const { return buttons_->button(QDialogButtonBox::Ok)->isEnabled(); }

void SettingsDialog::validate() {
    const bool real = real_->isChecked();
    plcAddress_->setEnabled(real);
    lidarPort_->setEnabled(real);
    lidarAddress_->setEnabled(real);
    seed_->setEnabled(simulated_->isChecked());
    const bool ownServer = resultTarget_->currentIndex() == 1;
    serverAddress_->setEnabled(ownServer);
    serverPort_->setEnabled(ownServer);
    const QString problem = settings().problem();
    problem_->setText(problem);
    problem_->setVisible(!problem.isEmpty());
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(problem.isEmpty());
}

}  // namespace wltcl::ui
