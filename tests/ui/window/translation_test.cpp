// Every text the operator sees must exist in Simplified Chinese.
#include <QAction>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QMenuBar>
#include <QPushButton>
#include <QTableWidget>
#include <QXmlStreamReader>
#include <QStandardPaths>
#include <QtTest>

#include "wltcl/ui/window/language.h"
#include "wltcl/ui/window/main_window.h"

class TranslationTest : public QObject {
    Q_OBJECT
private slots:
    void chineseIsAvailable() { QVERIFY(wltcl::ui::availableLanguages().contains(QStringLiteral("zh_CN"))); }

    void theTranslationFileHasNoUnfinishedMessage() {
        QFile file(QStringLiteral(WLTCL_SOURCE_DIR "/translations/wltcl_zh_CN.ts"));
        QVERIFY(file.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(&file);
        int messages = 0;
        while (!xml.atEnd()) {
            xml.readNext();
            if (xml.isStartElement() && xml.name() == QLatin1String("translation")) {
                ++messages;
                QVERIFY2(xml.attributes().value(QStringLiteral("type")).isEmpty(), "an unfinished or obsolete message");
            }
        }
        QVERIFY(messages >= 40);
    }

    void noVisibleStringIsLeftInEnglish() {
        QVERIFY(wltcl::ui::installLanguage(*QCoreApplication::instance(), QStringLiteral("zh_CN")));
        wltcl::ui::MainWindow window;
        QStringList texts{window.windowTitle()};
        for (QAction* action : window.findChildren<QAction*>())
            if (!action->text().isEmpty() && !action->isSeparator()) texts << action->text() << action->toolTip();
        for (QMenu* menu : window.menuBar()->findChildren<QMenu*>()) texts << menu->title();
        for (QDockWidget* dock : window.findChildren<QDockWidget*>()) texts << dock->windowTitle();
        for (QLabel* label : window.findChildren<QLabel*>())
            if (!label->text().isEmpty()) texts << label->text();
        for (QPushButton* button : window.findChildren<QPushButton*>()) texts << button->text();
        for (QTableWidget* table : window.findChildren<QTableWidget*>())
            for (int c = 0; c < table->columnCount(); ++c) texts << table->horizontalHeaderItem(c)->text();
        QVERIFY(texts.size() > 15);
        static const QRegularExpression english(QStringLiteral("[A-Za-z]{4,}"));
        for (const QString& text : texts) {
            QString stripped = text;
            // Product and key names stay as they are in a Chinese interface.
            stripped.remove(QStringLiteral("WLTCL")).remove(QStringLiteral("JSON")).remove(QStringLiteral("OpenGL")).remove(QStringLiteral("Ctrl"));
            QVERIFY2(!english.match(stripped).hasMatch(), qPrintable(QStringLiteral("untranslated: ") + text));
        }
    }
};

int main(int argc, char** argv) {
    QStandardPaths::setTestModeEnabled(true);  // history goes to a test location
    QApplication application(argc, argv);
    TranslationTest test;
    return QTest::qExec(&test, argc, argv);
}
#include "translation_test.moc"
