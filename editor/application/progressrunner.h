#pragma once

#include <QString>

#include <atomic>
#include <functional>

class QWidget;

namespace marionette {

/// Runs long work (reading a big file, automatic weights) on a worker thread while the event
/// loop keeps the window painted, with a window-modal progress dialog (Cancel) that appears when
/// the work takes longer than a moment. User input reaches only that dialog meanwhile, so no
/// other command runs on the window that waits.
class ProgressRunner
{
public:
    /// What the worker sees: set `percent` (0..100) as it goes, stop early when `cancel` is set.
    struct Progress
    {
        std::atomic<bool> cancel{false};
        std::atomic<int> percent{0};
    };
    using Work = std::function<void(Progress &progress)>;

    /// Runs `work` on a worker thread and returns when it has finished (also after a Cancel:
    /// the work is expected to stop soon). `progressParent` owns the dialog, `label` is its text.
    /// Returns false when the user cancelled.
    static bool run(const Work &work, QWidget *progressParent, const QString &label);
};

} // namespace marionette
