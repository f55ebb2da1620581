#pragma once

#include "model/documentcontent.h"

#include "model/io/ioerror.h"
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
        QStringList warnings;
    };

    /// Reads `path` (any registered format, by extension). `progressParent` owns the progress
    /// dialog (window-modal), `label` is its text.
    static Result read(const QString &path, QWidget *progressParent, const QString &label);
};

} // namespace marionette
