#include "openmeshlogcapture.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <QCoreApplication>

#include <map>
#include <streambuf>

namespace marionette {
namespace {

std::mutex &openMeshIoMutex()
{
    static std::mutex mutex;
    return mutex;
}

thread_local OpenMeshLogCapture *t_capture = nullptr;

// Why a stream buffer of OpenMesh's own streams rather than their connect()/disconnect(): the
// default targets (std::cerr, ...) would have to be disconnected, and mostream::disconnect()
// never frees what connect() allocated; and why not std::cerr.rdbuf(): that is the whole
// process's stderr, which other threads write to. One router per OpenMesh stream, installed
// once, lives for the process (never freed: OpenMesh may print during static destruction).
class LogRouter : public std::streambuf
{
public:
    LogRouter(OpenMesh::mostream &stream, int index)
        : m_stream(stream), m_original(stream.rdbuf()), m_index(index)
    {}

protected:
    int_type overflow(int_type c) override
    {
        if (traits_type::eq_int_type(c, traits_type::eof()))
            return traits_type::not_eof(c);
        line() += traits_type::to_char_type(c);
        if (c == '\n')
            flushLine();
        return c;
    }

    std::streamsize xsputn(const char *s, std::streamsize n) override
    {
        for (std::streamsize i = 0; i < n; ++i) {
            line() += s[i];
            if (s[i] == '\n')
                flushLine();
        }
        return n;
    }

    int sync() override
    {
        flushLine();
        return 0;
    }

private:
    // Partial lines per thread and stream, so that threads never mix their text.
    std::string &line()
    {
        thread_local std::string lines[3];
        return lines[m_index];
    }

    void flushLine()
    {
        std::string &text = line();
        if (text.empty())
            return;
        if (t_capture) {
            // omlog() is disabled in release builds; what it would not print is not captured.
            if (m_stream.is_enabled())
                t_capture->append(text);
        } else if (m_original) {
            m_original->sputn(text.data(), static_cast<std::streamsize>(text.size()));
            m_original->pubsync();
        }
        text.clear();
    }

    OpenMesh::mostream &m_stream;
    std::streambuf *m_original;
    int m_index;
};

void installRouters()
{
    static std::once_flag once;
    std::call_once(once, [] {
        int index = 0;
        for (OpenMesh::mostream *stream : {&omerr(), &omlog(), &omout()}) {
            auto *router = new LogRouter(*stream, index++);
            stream->rdbuf(router);
        }
    });
}

// Installed while the program starts (no other thread runs yet); the constructor below makes
// sure of it too, for programs whose static initialisation order differs.
[[maybe_unused]] const bool s_routersInstalled = (installRouters(), true);

void flushOpenMeshStreams()
{
    omerr().flush();
    omlog().flush();
    omout().flush();
}

} // namespace

OpenMeshLogCapture::OpenMeshLogCapture() : m_lock(openMeshIoMutex())
{
    installRouters();
    flushOpenMeshStreams(); // a partial line printed before belongs to nobody's capture
    m_outer = t_capture;
    t_capture = this;
}

OpenMeshLogCapture::~OpenMeshLogCapture()
{
    flushOpenMeshStreams();
    t_capture = m_outer;
}

QStringList OpenMeshLogCapture::messages() const
{
    flushOpenMeshStreams();
    // Readers repeat the same line per element ("Error setting Texture coordinates"): fold them.
    std::map<QString, int> counts;
    QStringList order;
    const QStringList lines = QString::fromLocal8Bit(m_buffer.c_str()).split(QLatin1Char('\n'));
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
