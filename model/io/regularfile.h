#pragma once

#include <QByteArray>
#include <QString>

namespace marionette {

/// Why `path` cannot be read as a file (it does not exist, or is a folder, a device, a named
/// pipe or a socket), or an empty string when it is a regular file (a symbolic link is
/// followed; a Qt resource counts as a file). Every reader asks this before it opens anything:
/// opening a named pipe blocks until someone writes to it, and a device such as /dev/zero has
/// no end, so reading it "whole" exhausts the memory.
QString regularFileProblem(const QString &path);

/// Reads the regular file `path` whole, bounded by its size when opened: at most `maxSize`
/// bytes (otherwise an error saying so), and a file that grows meanwhile is read up to the size
/// it had. False with a translated `*reason` (not naming the file) on failure.
bool readRegularFile(const QString &path, qint64 maxSize, QByteArray *bytes, QString *reason);

} // namespace marionette
