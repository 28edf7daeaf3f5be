#pragma once

#include <QString>
#include <QStringList>

class QCoreApplication;

namespace wltcl::ui {

// The languages the application speaks: "en" (the source) and those with a compiled translation.
QStringList availableLanguages();

// Installs the translation for `language` ("en", "zh_CN"); false when there is none. Call before
// the windows are created: their texts are set once.
bool installLanguage(QCoreApplication& application, const QString& language);

}  // namespace wltcl::ui
