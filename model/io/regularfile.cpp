#include "regularfile.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

#ifdef Q_OS_UNIX
#include <sys/stat.h>
#endif

namespace marionette {

QString regularFileProblem(const QString &path)
{
    const QFileInfo info(path);
    if (!info.exists())
        return QCoreApplication::translate("RegularFile", "the file does not exist");
    if (info.isDir())
        return QCoreApplication::translate("RegularFile", "this is a folder, not a file");
    if (info.isFile())
        return {};
#ifdef Q_OS_UNIX
    struct stat status;
    if (::stat(QFile::encodeName(path).constData(), &status) == 0) {
        if (S_ISCHR(status.st_mode) || S_ISBLK(status.st_mode))
            return QCoreApplication::translate("RegularFile", "this is a device, not a file");
        if (S_ISFIFO(status.st_mode))
            return QCoreApplication::translate("RegularFile",
                                               "this is a named pipe (FIFO), not a file");
        if (S_ISSOCK(status.st_mode))
            return QCoreApplication::translate("RegularFile", "this is a socket, not a file");
    }
#endif
    return QCoreApplication::translate("RegularFile", "this is not a file that can be read");
}

bool readRegularFile(const QString &path, qint64 maxSize, QByteArray *bytes, QString *reason)
{
    const QString problem = regularFileProblem(path);
    if (!problem.isEmpty()) {
        *reason = problem;
        return false;
    }
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *reason = QCoreApplication::translate("RegularFile", "cannot open the file: %1")
                      .arg(file.errorString());
        return false;
    }
    const qint64 size = file.size();
    if (size > maxSize) {
        *reason = QCoreApplication::translate("RegularFile",
                                              "the file is too large (%1 bytes; at most %2)")
                      .arg(size)
                      .arg(maxSize);
        return false;
    }
    // One block of the file's size: readAll() grows its buffer in steps, which costs a copy and,
    // over malloc's mmap threshold, fresh pages every time.
    QByteArray data(size, Qt::Uninitialized);
    const qint64 got = size > 0 ? file.read(data.data(), size) : 0;
    if (got < 0 || file.error() != QFileDevice::NoError) {
        *reason = QCoreApplication::translate("RegularFile", "cannot read the file: %1")
                      .arg(file.errorString());
        return false;
    }
    data.truncate(got); // shorter than its size said (truncated meanwhile): what is there
    *bytes = std::move(data);
    return true;
}

} // namespace marionette
