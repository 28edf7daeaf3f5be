#include "wltcl/ui/window/language.h"

#include <QCoreApplication>
#include <QDir>
#include <QTranslator>

namespace wltcl::ui {
namespace {

// The .qm files compiled from translations/*.ts are resources under this prefix.
const QString kPrefix = QStringLiteral(":/i18n");

}  // namespace

QStringList availableLanguages() {
    QStringList languages{QStringLiteral("en")};
    for (const QString& file : QDir(kPrefix).entryList({QStringLiteral("wltcl_*.qm")}))
        languages << file.mid(6, file.size() - 9);
    return languages;
}

bool installLanguage(QCoreApplication& application, const QString& language) {
    if (language == QLatin1String("en")) return true;
    auto* translator = new QTranslator(&application);
    if (!translator->load(kPrefix + QStringLiteral("/wltcl_") + language + QStringLiteral(".qm"))) {
        delete translator;
        return false;
    }
    return QCoreApplication::installTranslator(translator);
}

}  // namespace wltcl::ui
