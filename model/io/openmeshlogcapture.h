#pragma once

#include <QStringList>

#include <mutex>
#include <string>

namespace marionette {

/// While alive: holds the lock that serialises every OpenMesh::IO call (its reader and writer
/// modules are process-wide singletons with per-call state, so two threads must not use them at
/// once) and collects what OpenMesh prints on this thread through omerr(), omlog() and omout(),
/// so that its messages become warnings instead of noise on stderr. Nothing process-wide is
/// swapped: OpenMesh's three streams get, once, a stream buffer that hands each line to the
/// capture of the thread that printed it, and every other line to OpenMesh's own targets
/// (std::cerr, std::clog, std::cout) as before. Other threads' output is untouched.
class OpenMeshLogCapture
{
public:
    OpenMeshLogCapture();
    ~OpenMeshLogCapture();
    OpenMeshLogCapture(const OpenMeshLogCapture &) = delete;
    OpenMeshLogCapture &operator=(const OpenMeshLogCapture &) = delete;

    /// Non-empty lines OpenMesh printed so far (trimmed, duplicates folded with a count).
    QStringList messages() const;

    /// Appends one line OpenMesh printed on this capture's thread (used by the stream buffer).
    void append(const std::string &text) { m_buffer += text; }

private:
    std::unique_lock<std::mutex> m_lock;
    std::string m_buffer;
    OpenMeshLogCapture *m_outer = nullptr;
};

} // namespace marionette
