#include "wltcl/ui/window/log_dock.h"

#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/atomic_file.h"

namespace wltcl::ui {

LogDock::LogDock(QWidget* parent) : QDockWidget(tr("Log"), parent) {
    setObjectName(QStringLiteral("logDock"));
    auto* body = new QWidget(this);
    auto* layout = new QVBoxLayout(body);
    auto* bar = new QHBoxLayout;
    level_ = new QComboBox(body);
    level_->addItem(tr("Everything"), static_cast<int>(Level::Info));
    level_->addItem(tr("Warnings and errors"), static_cast<int>(Level::Warning));
    level_->addItem(tr("Errors only"), static_cast<int>(Level::Error));
    filter_ = new QLineEdit(body);
    filter_->setPlaceholderText(tr("Filter the log"));
    auto* save = new QPushButton(tr("Save log..."), body);
    bar->addWidget(level_);
    bar->addWidget(filter_, 1);
    bar->addWidget(save);
    layout->addLayout(bar);
    view_ = new QPlainTextEdit(body);
    view_->setReadOnly(true);
    layout->addWidget(view_);
    setWidget(body);
    connect(level_, &QComboBox::currentIndexChanged, this, &LogDock::refresh);
    connect(filter_, &QLineEdit::textChanged, this, &LogDock::refresh);
    connect(save, &QPushButton::clicked, this, &LogDock::chooseFile);
}

QString LogDock::lineOf(const Entry& entry) const {
    const QString level = entry.level == Level::Error ? tr("ERROR") : entry.level == Level::Warning ? tr("WARNING") : QString();
    return entry.time.toString(Qt::ISODate) + QStringLiteral("  ") + (level.isEmpty() ? QString() : level + QStringLiteral("  ")) +
           entry.text;
}

bool LogDock::shown(const Entry& entry) const {
    return static_cast<int>(entry.level) >= level_->currentData().toInt() &&
           (filter_->text().isEmpty() || entry.text.contains(filter_->text(), Qt::CaseInsensitive));
}

void LogDock::add(const QString& message, Level level) {
    entries_.push_back({QDateTime::currentDateTime(), level, message});
    if (entries_.size() > kKeptEntries) {
        entries_.pop_front();
        return refresh();
    }
    if (shown(entries_.back())) view_->appendPlainText(lineOf(entries_.back()));
}

void LogDock::setFilter(Level level, const QString& text) {
    level_->setCurrentIndex(level_->findData(static_cast<int>(level)));
    filter_->setText(text);
    refresh();
}

void LogDock::refresh() {
    QStringList lines;
    for (const Entry& entry : entries_)
        if (shown(entry)) lines << lineOf(entry);
    view_->setPlainText(lines.join(QLatin1Char('\n')));
}

QString LogDock::shownText() const { return view_->toPlainText(); }

bool LogDock::saveTo(const QString& path) {
    QString text;
    for (const Entry& entry : entries_) text += lineOf(entry) + QLatin1Char('\n');
    try {
        core::writeTextAtomically(path.toStdString(), text.toStdString());
    } catch (const core::InputError& error) {
        error_ = QString::fromUtf8(error.what());
        add(tr("Cannot save the log: %1").arg(error_), Level::Error);
        return false;
    }
    return true;
}

void LogDock::chooseFile() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save log"), QStringLiteral("wltcl-log.txt"), tr("Text (*.txt)"));
    if (!path.isEmpty()) saveTo(path);
}

}  // namespace wltcl::ui
