#pragma once

#include <QObject>
#include <QStringList>

namespace wltcl::ui {

class MainWindow;

// Drives the window from a script, for `wltcl --offscreen --script FILE` in CI and smoke tests.
// One command per line, '#' starts a comment:
//   open PATH          load a PCD/PLY cloud
//   locate             locate the truck and wait for the result
//   save-result PATH   write the result JSON
//   save-csv PATH      write the corners as CSV
//   save-cloud PATH    write the loaded cloud as PCD
//   quit               stop here
// A failing command ends the run with exit code 2 and a message naming the line.
class ScriptRunner : public QObject {
    Q_OBJECT
public:
    ScriptRunner(MainWindow& window, QStringList lines, QObject* parent = nullptr);
    void start();
    QString error() const { return error_; }

signals:
    void finished(int exitCode);

private:
    void runNext();
    void fail(const QString& message);
    bool screenshotDialog(const QString& argument);

    MainWindow& window_;
    QStringList lines_;
    int next_ = 0;
    bool opened_ = false;  // a file was opened since the last scan
    QString error_;
};

}  // namespace wltcl::ui
