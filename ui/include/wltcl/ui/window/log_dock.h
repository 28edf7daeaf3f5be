#pragma once

#include <QDateTime>
#include <QDockWidget>
#include <QString>

#include <deque>

class QComboBox;
class QLineEdit;
class QPlainTextEdit;

namespace wltcl::ui {

// Every state change, fault and message of the session, with its time and level; shown filtered
// by level and text, saved as a text file for a service report.
class LogDock : public QDockWidget {
    Q_OBJECT
public:
    enum class Level { Info, Warning, Error };

    explicit LogDock(QWidget* parent = nullptr);

    void add(const QString& message, Level level = Level::Info);
    // Shown: at least `level`, containing `text` (case-insensitive).
    void setFilter(Level level, const QString& text);
    QString shownText() const;
    // The whole log, unfiltered; false with the reason in lastError() when the file cannot be written.
    bool saveTo(const QString& path);
    QString lastError() const { return error_; }

    static constexpr std::size_t kKeptEntries = 5000;

private:
    struct Entry {
        QDateTime time;
        Level level;
        QString text;
    };
    QString lineOf(const Entry& entry) const;
    bool shown(const Entry& entry) const;
    void refresh();
    void chooseFile();

    std::deque<Entry> entries_;
    QComboBox* level_ = nullptr;
    QLineEdit* filter_ = nullptr;
    QPlainTextEdit* view_ = nullptr;
    QString error_;
};

}  // namespace wltcl::ui
