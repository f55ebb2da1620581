#include "editor/application/progressrunner.h"

#include <QApplication>
#include <QEvent>
#include <QEventLoop>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QTimer>
#include <QWindow>
#include <QtConcurrent/QtConcurrentRun>

#include <memory>

namespace marionette {

namespace {

/// While the work runs, user input may only reach the progress dialog: the nested event loop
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

} // namespace

bool ProgressRunner::run(const Work &work, QWidget *progressParent, const QString &label)
{
    // Shared with the worker; we wait for it below, shared ownership keeps that safe anyway.
    auto progress = std::make_shared<Progress>();
    QFuture<void> future = QtConcurrent::run([work, progress]() { work(*progress); });

    QProgressDialog dialog(label, QCoreApplication::translate("FileLoader", "Cancel"), 0, 100,
                           progressParent);
    dialog.setWindowModality(Qt::WindowModal);
    dialog.setMinimumDuration(500);
    dialog.setAutoClose(false);
    dialog.setAutoReset(false);
    dialog.setValue(0);
    QObject::connect(&dialog, &QProgressDialog::canceled, [progress] { progress->cancel = true; });

    InputBlocker blocker(&dialog);
    QEventLoop loop;
    QFutureWatcher<void> watcher;
    QObject::connect(&watcher, &QFutureWatcherBase::finished, &loop, &QEventLoop::quit);
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, &dialog,
                     [&dialog, progress] { dialog.setValue(progress->percent.load()); });
    poll.start(50);
    watcher.setFuture(future);
    if (!future.isFinished())
        loop.exec();
    poll.stop();
    future.waitForFinished();
    dialog.hide();
    return !progress->cancel.load();
}

} // namespace marionette
