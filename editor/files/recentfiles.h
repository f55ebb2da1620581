#pragma once

#include <QObject>
#include <QStringList>

namespace marionette {

/// The most recently opened or saved files, newest first, kept in QSettings between runs.
class RecentFiles : public QObject
{
    Q_OBJECT

public:
    static constexpr int kMaxFiles = 10;

    explicit RecentFiles(QObject *parent = nullptr);

    QStringList files() const { return m_files; }
    /// Moves `path` (made absolute) to the front, dropping the oldest beyond kMaxFiles.
    void add(const QString &path);
    void remove(const QString &path);
    void clear();

Q_SIGNALS:
    void changed();

private:
    void store();

    QStringList m_files;
};

} // namespace marionette
