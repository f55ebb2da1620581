#pragma once

#include <QStringList>

#include <memory>
#include <mutex>
#include <sstream>

namespace marionette {

/// While alive: holds the lock that serialises every OpenMesh::IO call (its reader and writer
/// modules are process-wide singletons with per-call state, so two threads must not use them at
/// once) and diverts what OpenMesh prints (omerr()/omlog()/omout() end in std::cerr, std::clog
/// and std::cout) into a buffer, so that its messages become warnings instead of noise on
/// stderr. Other threads writing to those std streams meanwhile land in the buffer too.
class OpenMeshLogCapture
{
public:
    OpenMeshLogCapture();
    ~OpenMeshLogCapture();
    OpenMeshLogCapture(const OpenMeshLogCapture &) = delete;
    OpenMeshLogCapture &operator=(const OpenMeshLogCapture &) = delete;

    /// Non-empty lines OpenMesh printed so far (trimmed, duplicates folded with a count).
    QStringList messages() const;

private:
    std::unique_lock<std::mutex> m_lock;
    std::ostringstream m_buffer;
    std::streambuf *m_oldErr = nullptr;
    std::streambuf *m_oldLog = nullptr;
    std::streambuf *m_oldOut = nullptr;
};

} // namespace marionette
