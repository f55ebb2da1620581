#pragma once

// Shared by the libFuzzer targets (tests/fuzz/fuzz_*.cpp): a violated invariant aborts, which
// libFuzzer reports as a crash and saves the input; readers that need a path get the input in
// one file per process (in /dev/shm when there, so the writes stay in memory).

#include <QByteArray>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QString>

#include <cstdio>
#include <cstdlib>
#include <unistd.h>

namespace fuzzutil {

[[noreturn]] inline void die(const char *target, const char *what, const QString &detail = {})
{
    std::fprintf(stderr, "%s: %s %s\n", target, what, qPrintable(detail));
    std::abort();
}

/// A path named *.`extension`, private to this process, holding `data` after each call.
inline QString inputFile(const char *extension, const uint8_t *data, size_t size)
{
    static const QString path = [&] {
        const QString dir = QDir(QStringLiteral("/dev/shm")).exists() ? QStringLiteral("/dev/shm")
                                                                      : QDir::tempPath();
        return QStringLiteral("%1/marionette-fuzz-%2.%3")
            .arg(dir)
            .arg(::getpid())
            .arg(QLatin1String(extension));
    }();
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
        file.write(reinterpret_cast<const char *>(data), qint64(size)) != qint64(size))
        die("fuzz", "cannot write the input file", path);
    return path;
}

/// Translations and QCoreApplication::translate() need no application object, but Qt's
/// logging and a few file functions behave better with one.
inline void ensureApplication()
{
    static int argc = 1;
    static char name[] = "fuzz";
    static char *argv[] = {name, nullptr};
    if (!QCoreApplication::instance())
        new QCoreApplication(argc, argv); // lives for the process
}

} // namespace fuzzutil
