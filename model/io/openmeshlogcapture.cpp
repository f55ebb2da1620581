#include "openmeshlogcapture.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <QCoreApplication>

#include <iostream>
#include <map>

namespace marionette {
namespace {

std::mutex &openMeshIoMutex()
{
    static std::mutex mutex;
    return mutex;
}

} // namespace

OpenMeshLogCapture::OpenMeshLogCapture() : m_lock(openMeshIoMutex())
{
    // OpenMesh's streams write to std::cerr (omerr), std::clog (omlog) and std::cout (omout);
    // pointing those at the buffer captures them (and the few lines its readers print to
    // std::cerr directly). Reconnecting OpenMesh's streams instead would leak: its
    // mostream::disconnect() never frees the target that connect() allocated.
    m_oldErr = std::cerr.rdbuf(m_buffer.rdbuf());
    m_oldLog = std::clog.rdbuf(m_buffer.rdbuf());
    m_oldOut = std::cout.rdbuf(m_buffer.rdbuf());
}

OpenMeshLogCapture::~OpenMeshLogCapture()
{
    omerr().flush();
    omlog().flush();
    omout().flush();
    std::cerr.rdbuf(m_oldErr);
    std::clog.rdbuf(m_oldLog);
    std::cout.rdbuf(m_oldOut);
}

QStringList OpenMeshLogCapture::messages() const
{
    omerr().flush();
    omlog().flush();
    omout().flush();
    // Readers repeat the same line per element ("Error setting Texture coordinates"): fold them.
    std::map<QString, int> counts;
    QStringList order;
    const QStringList lines =
        QString::fromLocal8Bit(m_buffer.str().c_str()).split(QLatin1Char('\n'));
    for (const QString &raw : lines) {
        const QString line = raw.trimmed();
        if (line.isEmpty() || line.startsWith(QLatin1String("[OBJWriter] : write file")) ||
            line.startsWith(QLatin1String("[STLWriter] : write")))
            continue;
        if (counts[line]++ == 0)
            order << line;
    }
    QStringList result;
    for (const QString &line : order) {
        const int n = counts[line];
        result << (n == 1
                       ? line
                       : QCoreApplication::translate("OpenMeshFormat", "%1 (%n times)", nullptr, n)
                             .arg(line));
    }
    return result;
}

} // namespace marionette
