#pragma once

#include "model/documentcontent.h"

#include "model/io/fileformat.h"
#include "model/io/ioerror.h"

#include <functional>
#include <memory>

#include <QString>
#include <QStringList>

class QWidget;

namespace marionette {

/// Reads a file into a DocumentContent in a worker thread (QtConcurrent) while the event loop
/// keeps the window responsive; a progress dialog with Cancel appears when the read takes
/// longer than a moment. The caller's document is not involved: it is only changed (by the
/// caller) once the read succeeded.
class FileLoader
{
public:
    struct Result
    {
        bool ok = false;
        bool cancelled = false;
        /// Held by pointer: the result travels worker -> QFuture -> caller -> Document, and a
        /// DocumentContent moved by value deep-copies its OpenMesh mesh each time.
        std::unique_ptr<DocumentContent> content = std::make_unique<DocumentContent>();
        IoError error;
        /// Data the read lost or changed (worth a dialog).
        QStringList warnings;
        /// Normal import steps (polygons split, names made MS3D-safe, a missing .mtl): for the
        /// status bar or an import report (ReadOptions::notes).
        QStringList notes;
    };

    /// What reads the file on the worker thread: FormatRegistry::readFile() unless a test set
    /// another.
    using ReadFunction =
        std::function<bool(const QString &path, DocumentContent *out, IoError *error,
                           QStringList *warnings, const ReadOptions &options)>;
    /// For tests: reads through `read` instead (empty: the real read again), so that a test can
    /// make a read last until it is cancelled, whatever the machine's speed.
    static void setReadFunctionForTests(ReadFunction read);

    /// Reads `path` (any registered format, by extension). `progressParent` owns the progress
    /// dialog (window-modal), `label` is its text.
    static Result read(const QString &path, QWidget *progressParent, const QString &label);
};

} // namespace marionette
