#pragma once

#include <QDateTime>
#include <QList>
#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>

class QLockFile;

namespace marionette {

class Document;
struct DocumentContent;
struct IoError;

/// Autosave to a recovery file, and recovery after a crash.
///
/// Each running editor owns a session in the recovery folder (by default
/// QStandardPaths::AppDataLocation/recovery): `<session>.lock` (a QLockFile held while the
/// process lives), `<session>.glb` (the document as a glTF project, which holds whatever a project
/// has, written every interval
/// while there are unsaved changes) and `<session>.json` (the document's own file path and the
/// time of the save). A clean exit removes all three. At the next start, a session whose lock
/// is stale (its process is gone) and that has a recovery file is an orphan the user may recover.
class Autosave : public QObject
{
    Q_OBJECT

public:
    /// A recovery file left by a session whose process is gone.
    struct Orphan
    {
        QString recoveryFile;
        /// The file the document came from or was saved to (empty for an untitled document).
        QString originalPath;
        QDateTime savedAt;
    };

    explicit Autosave(Document *document, QObject *parent = nullptr);
    ~Autosave() override;

    /// The folder sessions live in (default: AppDataLocation/recovery).
    static QString defaultDirectory();
    QString directory() const { return m_directory; }
    /// Must be called before start().
    void setDirectory(const QString &directory);

    /// Milliseconds between autosaves; 0 stops the timer (saveNow() still works).
    void setInterval(int milliseconds);
    int interval() const { return m_interval; }

    /// Takes this session's lock; false (with the reason) if the folder is not writable.
    bool start(QString *error = nullptr);
    bool isStarted() const { return m_lock != nullptr; }
    QString recoveryFile() const;

    /// Writes the recovery file now if the document has unsaved changes it does not hold yet,
    /// and removes it when the document has none. Does nothing before start(). False with the
    /// reason when writing failed.
    bool saveNow(QString *error = nullptr);
    /// Ends the session cleanly: removes its lock, recovery file and info.
    void stop();

    /// Sessions in `directory` whose process is gone and that left a recovery file.
    static QList<Orphan> findOrphans(const QString &directory);
    /// Reads an orphan's recovery file (the project format) into `*out`.
    static bool readOrphan(const Orphan &orphan, DocumentContent *out, IoError *error);
    /// Removes an orphan's files (after recovering it or when the user declines).
    static void discardOrphan(const Orphan &orphan);

Q_SIGNALS:
    /// After each attempt of the timer (ok false with a message on failure).
    void autosaved(bool ok, const QString &error);

private:
    QString sessionPath(const QString &suffix) const;
    void removeSessionFiles();

    Document *m_document;
    QString m_directory;
    QString m_session;
    std::unique_ptr<QLockFile> m_lock;
    QTimer m_timer;
    int m_interval = 0;
    /// The document changed since the recovery file was last written.
    bool m_dirty = true;
    bool m_deferred = false; // a timer tick fell in a drag
    bool m_written = false;
};

} // namespace marionette
