#include "editor/files/fileloader.h"

#include "model/io/formatregistry.h"

#include <QApplication>
#include <QEvent>
#include <QEventLoop>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QTimer>
#include <QWindow>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>
#include <memory>

namespace marionette {

namespace {

/// While a file loads, user input may only reach the progress dialog: the nested event loop
/// must not run another command (open, import, close) on the window that is waiting. The
/// dialog's own window-modality covers this once it is shown; this covers the moment before.
class InputBlocker : public QObject
{
public:
    explicit InputBlocker(QWidget *allowed) : m_allowed(allowed) { qApp->installEventFilter(this); }
    ~InputBlocker() override { qApp->removeEventFilter(this); }

protected:
    bool eventFilter(QObject *watched, QEvent *event) override
    {
        switch (event->type()) {
        case QEvent::MouseButtonPress:
        case QEvent::MouseButtonRelease:
        case QEvent::MouseButtonDblClick:
        case QEvent::KeyPress:
        case QEvent::KeyRelease:
        case QEvent::ShortcutOverride:
        case QEvent::Shortcut:
        case QEvent::Wheel:
        case QEvent::Drop:
        case QEvent::Close: {
            // Events reach the dialog's QWindow first, then its widgets.
            auto *widget = qobject_cast<QWidget *>(watched);
            if (widget && widget->window() == m_allowed)
                return false;
            if (watched == m_allowed->windowHandle())
                return false;
            event->ignore();
            return true;
        }
        default:
            return false;
        }
    }

private:
    QWidget *m_allowed;
};

FileLoader::ReadFunction &readFunction()
{
    static FileLoader::ReadFunction function;
    return function;
}

} // namespace

void FileLoader::setReadFunctionForTests(ReadFunction read)
{
    readFunction() = std::move(read);
}

FileLoader::Result FileLoader::read(const QString &path, QWidget *progressParent,
                                    const QString &label)
{
    // Shared with the worker, which may outlive this call only if the loop below is left
    // early; it is not (we wait for the future), but shared ownership keeps that safe anyway.
    struct Shared
    {
        std::atomic<bool> cancel{false};
        std::atomic<int> percent{0};
    };
    auto shared = std::make_shared<Shared>();

    const ReadFunction readFile =
        readFunction() ? readFunction() : ReadFunction(&FormatRegistry::readFile);
    QFuture<Result> future = QtConcurrent::run([path, shared, readFile]() {
        Result result;
        ReadOptions options;
        options.cancel = &shared->cancel;
        options.progress = [shared](int percent) { shared->percent.store(percent); };
        options.notes = &result.notes;
        result.ok = readFile(path, result.content.get(), &result.error, &result.warnings, options);
        result.cancelled = !result.ok && shared->cancel.load();
        return result;
    });

    QProgressDialog progress(label, QCoreApplication::translate("FileLoader", "Cancel"), 0, 100,
                             progressParent);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(500);
    progress.setAutoClose(false);
    progress.setAutoReset(false);
    progress.setValue(0);
    QObject::connect(&progress, &QProgressDialog::canceled, [shared] { shared->cancel = true; });

    InputBlocker blocker(&progress);
    QEventLoop loop;
    QFutureWatcher<Result> watcher;
    QObject::connect(&watcher, &QFutureWatcherBase::finished, &loop, &QEventLoop::quit);
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, &progress,
                     [&progress, shared] { progress.setValue(shared->percent.load()); });
    poll.start(50);
    watcher.setFuture(future);
    if (!future.isFinished())
        loop.exec();
    poll.stop();
    future.waitForFinished();
    progress.hide();
    return future.takeResult();
}

} // namespace marionette
