#pragma once

#include <QDialog>

#include "wltcl/ui/window/app_settings.h"

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QRadioButton;
class QSpinBox;

namespace wltcl::ui {

// Settings: devices, ports, the site file, the sweep, where results go, the language. OK stays
// disabled while a value cannot be used, and a line says which and why.
class SettingsDialog : public QDialog {
    Q_OBJECT
public:
    explicit SettingsDialog(const AppSettings& settings, QWidget* parent = nullptr);

    AppSettings settings() const;
    QString problemText() const;
    bool acceptable() const;

    // The widgets, for tests that fill the form as a user would.
    QRadioButton* realDevicesButton() const { return real_; }
    QLineEdit* plcAddressEdit() const { return plcAddress_; }
    QDoubleSpinBox* sweepEndEdit() const { return sweepEnd_; }

private:
    QWidget* devicesGroup(const AppSettings& s);
    QWidget* sweepGroup(const AppSettings& s);
    QWidget* resultsGroup(const AppSettings& s);
    void chooseSiteFile();
    void chooseParametersFile();
    void validate();

    QRadioButton *simulated_ = nullptr, *real_ = nullptr, *none_ = nullptr;
    QLineEdit* plcAddress_ = nullptr;
    QSpinBox* lidarPort_ = nullptr;
    QLineEdit* lidarAddress_ = nullptr;
    AppSettings original_;  // what the dialog does not show is kept as it was
    QSpinBox* seed_ = nullptr;
    QLineEdit* siteFile_ = nullptr;
    QLineEdit* parametersFile_ = nullptr;
    QDoubleSpinBox *sweepStart_ = nullptr, *sweepEnd_ = nullptr, *sweepSpeed_ = nullptr;
    QComboBox* sweepDensity_ = nullptr;
    QComboBox* resultTarget_ = nullptr;
    QLineEdit* serverAddress_ = nullptr;
    QSpinBox* serverPort_ = nullptr;
    QComboBox* language_ = nullptr;
    QComboBox* units_ = nullptr;
    QLabel* problem_ = nullptr;
    QDialogButtonBox* buttons_ = nullptr;
};

}  // namespace wltcl::ui
