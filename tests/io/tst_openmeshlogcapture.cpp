// OpenMeshLogCapture (issue 10 §1): what OpenMesh prints on the capturing thread becomes
// messages; nothing else in the process is touched: another thread's std::cerr and even its
// OpenMesh messages still reach stderr while a capture is alive.

#include "model/io/openmeshlogcapture.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <condition_variable>
#include <cstdio>
#include <fcntl.h>
#include <iostream>
#include <mutex>
#include <thread>
#include <unistd.h>

using namespace marionette;

namespace {

// Runs `body` with file descriptor 2 sent to a file; returns what reached it.
template <typename Body> QByteArray stderrOf(const QString &file, Body body)
{
    std::cerr.flush();
    fflush(stderr);
    const int saved = dup(2);
    const int fd = open(QFile::encodeName(file).constData(), O_CREAT | O_TRUNC | O_WRONLY, 0600);
    dup2(fd, 2);
    body();
    std::cerr.flush();
    omerr().flush();
    fflush(stderr);
    dup2(saved, 2);
    ::close(fd);
    ::close(saved);
    QFile f(file);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestOpenMeshLogCapture : public QObject
{
    Q_OBJECT

private slots:
    void capturesOpenMeshOnItsThread()
    {
        QTemporaryDir dir;
        QStringList messages;
        const QByteArray printed = stderrOf(dir.filePath("err"), [&] {
            OpenMeshLogCapture capture;
            omerr() << "[Reader] : something odd\n";
            omerr() << "[Reader] : something odd\n";
            omerr() << "another line" << std::endl;
            messages = capture.messages();
        });
        QCOMPARE(printed, QByteArray());
        QCOMPARE(messages.size(), 2);
        QVERIFY2(messages[0].contains(QStringLiteral("something odd")) &&
                     messages[0].contains(QStringLiteral("2")),
                 qPrintable(messages.join('|')));
        QCOMPARE(messages[1], QStringLiteral("another line"));
    }

    void otherThreadsKeepTheirStderr()
    {
        QTemporaryDir dir;
        std::mutex mutex;
        std::condition_variable changed;
        int stage = 0;
        QStringList messages;
        const QByteArray printed = stderrOf(dir.filePath("err"), [&] {
            std::thread worker([&] {
                OpenMeshLogCapture capture;
                {
                    std::unique_lock lock(mutex);
                    stage = 1;
                    changed.notify_all();
                    changed.wait(lock, [&] { return stage == 2; });
                }
                omerr() << "worker's OpenMesh line\n";
                messages = capture.messages();
            });
            {
                std::unique_lock lock(mutex);
                changed.wait(lock, [&] { return stage == 1; });
            }
            // The worker's capture is alive now: this thread's output is not its business.
            std::cerr << "main thread's own line" << std::endl;
            omerr() << "main thread's OpenMesh line" << std::endl;
            {
                std::lock_guard lock(mutex);
                stage = 2;
            }
            changed.notify_all();
            worker.join();
        });
        QVERIFY2(printed.contains("main thread's own line"), printed.constData());
        QVERIFY2(printed.contains("main thread's OpenMesh line"), printed.constData());
        QVERIFY2(!printed.contains("worker's"), printed.constData());
        QCOMPARE(messages, QStringList(QStringLiteral("worker's OpenMesh line")));
    }
};

QTEST_GUILESS_MAIN(TestOpenMeshLogCapture)
#include "tst_openmeshlogcapture.moc"
