#include "editor/files/autosave.h"

#include "model/document.h"
#include "model/io/formatregistry.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QSaveFile>
#include <QStandardPaths>

namespace marionette {

namespace {
const QLatin1String kLockSuffix(".lock");
// glTF holds whatever a project has (MS3D stops at 65,534 vertices and 31 Latin-1 characters a
// name), so every document can be kept. Sessions of older versions left .ms3d files: still
// offered.
const QLatin1String kRecoverySuffix(".glb");
const QLatin1String kOldRecoverySuffix(".ms3d");
const QLatin1String kInfoSuffix(".json");
} // namespace

Autosave::Autosave(Document *document, QObject *parent)
    : QObject(parent), m_document(document), m_directory(defaultDirectory())
{
    // pid + start time: a crashed session whose pid is reused later is never taken for ours.
    m_session = QStringLiteral("session-%1-%2")
                    .arg(QCoreApplication::applicationPid())
                    .arg(QDateTime::currentMSecsSinceEpoch());
    connect(document, &Document::changed, this, [this] { m_dirty = true; });
    connect(&m_timer, &QTimer::timeout, this, [this] {
        // In the middle of a drag the document holds a preview, not an edit: wait for its end.
        if (m_document->isInteracting()) {
            m_deferred = true;
            return;
        }
        QString error;
        const bool ok = saveNow(&error);
        Q_EMIT autosaved(ok, error);
    });
    connect(document, &Document::interactionChanged, this, [this](bool interacting) {
        if (interacting || !m_deferred)
            return;
        m_deferred = false;
        QString error;
        const bool ok = saveNow(&error);
        Q_EMIT autosaved(ok, error);
    });
}

Autosave::~Autosave()
{
    stop();
}

QString Autosave::defaultDirectory()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           QStringLiteral("/recovery");
}

void Autosave::setDirectory(const QString &directory)
{
    Q_ASSERT(!isStarted());
    m_directory = directory;
}

void Autosave::setInterval(int milliseconds)
{
    m_interval = std::max(0, milliseconds);
    if (m_interval > 0 && isStarted())
        m_timer.start(m_interval);
    else
        m_timer.stop();
}

bool Autosave::start(QString *error)
{
    if (isStarted())
        return true;
    if (!QDir().mkpath(m_directory)) {
        if (error)
            *error = tr("Cannot create the recovery folder %1.").arg(m_directory);
        return false;
    }
    auto lock = std::make_unique<QLockFile>(sessionPath(kLockSuffix));
    // Never stale by age: only a dead owner makes a session an orphan.
    lock->setStaleLockTime(0);
    if (!lock->tryLock(100)) {
        if (error)
            *error = tr("Cannot lock the recovery file %1.").arg(sessionPath(kLockSuffix));
        return false;
    }
    m_lock = std::move(lock);
    if (m_interval > 0)
        m_timer.start(m_interval);
    return true;
}

QString Autosave::recoveryFile() const
{
    return sessionPath(kRecoverySuffix);
}

QString Autosave::sessionPath(const QString &suffix) const
{
    return m_directory + QLatin1Char('/') + m_session + suffix;
}

bool Autosave::saveNow(QString *error)
{
    if (!isStarted())
        return true; // not autosaving (tests, scripted runs): nothing to keep up to date
    if (!m_document->isModified()) {
        // Nothing unsaved: a recovery file would only offer an outdated copy.
        removeSessionFiles();
        return true;
    }
    if (m_written && !m_dirty)
        return true;
    IoError ioError;
    QStringList warnings;
    if (!FormatRegistry::writeFile(recoveryFile(), m_document->content(), WriteOptions{}, &ioError,
                                   &warnings)) {
        if (error)
            *error = ioError.message();
        return false;
    }
    QJsonObject info;
    info.insert(QStringLiteral("originalPath"), m_document->filePath());
    info.insert(QStringLiteral("savedAt"),
                QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
    QSaveFile infoFile(sessionPath(kInfoSuffix));
    if (!infoFile.open(QIODevice::WriteOnly) || infoFile.write(QJsonDocument(info).toJson()) < 0 ||
        !infoFile.commit()) {
        if (error)
            *error = tr("Cannot write %1: %2").arg(infoFile.fileName(), infoFile.errorString());
        return false;
    }
    m_written = true;
    m_dirty = false;
    return true;
}

void Autosave::removeSessionFiles()
{
    QFile::remove(sessionPath(kRecoverySuffix));
    QFile::remove(sessionPath(kInfoSuffix));
    m_written = false;
}

void Autosave::stop()
{
    m_timer.stop();
    if (!m_lock)
        return;
    removeSessionFiles();
    m_lock->unlock();
    m_lock.reset();
}

QList<Autosave::Orphan> Autosave::findOrphans(const QString &directory)
{
    QList<Orphan> orphans;
    const QDir dir(directory);
    // A lock we can take is stale: its owner is gone. One we cannot take is alive.
    auto staleLock = [](const QString &lockPath) {
        QLockFile lock(lockPath);
        lock.setStaleLockTime(0);
        if (!lock.tryLock(0))
            return false;
        lock.unlock(); // removes the file: a stale lock is cleaned up here
        return true;
    };
    const QStringList files = dir.entryList(
        {QStringLiteral("*") + kRecoverySuffix, QStringLiteral("*") + kOldRecoverySuffix},
        QDir::Files, QDir::Time);
    for (const QString &file : files) {
        const QString base = dir.filePath(QFileInfo(file).completeBaseName());
        if (QFileInfo::exists(base + kLockSuffix) && !staleLock(base + kLockSuffix))
            continue;
        Orphan orphan;
        orphan.recoveryFile = dir.filePath(file);
        orphan.savedAt = QFileInfo(orphan.recoveryFile).lastModified();
        QFile infoFile(base + kInfoSuffix);
        if (infoFile.open(QIODevice::ReadOnly)) {
            const QJsonObject info = QJsonDocument::fromJson(infoFile.readAll()).object();
            orphan.originalPath = info.value(QStringLiteral("originalPath")).toString();
            const QDateTime savedAt = QDateTime::fromString(
                info.value(QStringLiteral("savedAt")).toString(), Qt::ISODateWithMs);
            if (savedAt.isValid())
                orphan.savedAt = savedAt.toLocalTime();
        }
        orphans << orphan;
    }
    // Locks a crashed session left without anything to recover: clean them up too.
    for (const QString &lock : dir.entryList({QStringLiteral("*") + kLockSuffix}, QDir::Files)) {
        const QString base = dir.filePath(QFileInfo(lock).completeBaseName());
        if (!QFileInfo::exists(base + kRecoverySuffix) &&
            !QFileInfo::exists(base + kOldRecoverySuffix))
            staleLock(dir.filePath(lock));
    }
    return orphans;
}

bool Autosave::readOrphan(const Orphan &orphan, DocumentContent *out, IoError *error)
{
    QStringList warnings;
    return FormatRegistry::readFile(orphan.recoveryFile, out, error, &warnings);
}

void Autosave::discardOrphan(const Orphan &orphan)
{
    const QFileInfo info(orphan.recoveryFile);
    const QString base = info.absolutePath() + QLatin1Char('/') + info.completeBaseName();
    QFile::remove(orphan.recoveryFile);
    QFile::remove(base + kInfoSuffix);
    QFile::remove(base + kLockSuffix);
}

} // namespace marionette
