#pragma once

// Runs the built marionette-cli and writes input files for it.

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QtTest>

namespace clitest {

struct Result
{
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
    QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
    /// stderr as one string without the final newline.
    QString errorLine() const { return QString::fromUtf8(err).trimmed(); }
};

inline QString binary()
{
    return QStringLiteral(MARIONETTE_BINARY_DIR "/cli/marionette-cli");
}

/// Runs marionette-cli in the C locale (English messages, whatever the machine's language),
/// or with `language` (e.g. "es") as the user's language.
inline Result run(const QStringList &arguments, const QString &language = QString())
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const char *name : {"LANGUAGE", "LC_ALL", "LC_MESSAGES", "LANG"})
        env.remove(QString::fromLatin1(name));
    if (language.isEmpty()) {
        env.insert(QStringLiteral("LC_ALL"), QStringLiteral("C"));
    } else {
        env.insert(QStringLiteral("LANGUAGE"), language);
        env.insert(QStringLiteral("LANG"), language + QStringLiteral(".UTF-8"));
    }
    p.setProcessEnvironment(env);
    p.start(binary(), arguments);
    Result r;
    if (!p.waitForFinished(30000) || p.exitStatus() != QProcess::NormalExit)
        return r;
    r.exitCode = p.exitCode();
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

inline QString write(const QDir &dir, const QString &name, const QByteArray &content)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        f.write(content);
    return path;
}

inline QString write(const QDir &dir, const QString &name, const QJsonObject &content)
{
    return write(dir, name, QJsonDocument(content).toJson());
}

/// The 16 numbers of a JSON array, or an empty vector if it is not one.
inline std::vector<double> numbers(const QJsonValue &v)
{
    std::vector<double> out;
    for (const QJsonValue &x : v.toArray())
        out.push_back(x.toDouble());
    return out;
}

inline double maxDiff(const std::vector<double> &a, const std::vector<double> &b)
{
    if (a.size() != b.size())
        return 1e300;
    double m = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        m = std::max(m, std::abs(a[i] - b[i]));
    return m;
}

} // namespace clitest
