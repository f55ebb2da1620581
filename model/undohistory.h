#pragma once

#include <QObject>

#include <cstddef>
#include <memory>

class QUndoStack;

namespace marionette {

class Document;
class DocumentCommand;

/// The document's undo history: a QUndoStack of DocumentCommands under a memory budget. When
/// the commands' memoryUsage() adds up to more than the budget after a push, the oldest steps
/// are dropped (never the newest one), and droppedSteps() counts them for the History panel.
///
/// QUndoStack can only limit the number of steps, and only on an empty stack; so each step on
/// the stack is a thin entry sharing its command, and trimming rebuilds the stack from the
/// entries it keeps without running them (the clean state and the redo steps survive).
class UndoHistory : public QObject
{
    Q_OBJECT

public:
    /// What a new history allows: a few full copies of a big mesh.
    static constexpr std::size_t kDefaultBudget = std::size_t(512) << 20;

    explicit UndoHistory(Document *document);
    ~UndoHistory() override;

    QUndoStack *stack() const { return m_stack.get(); }

    /// Pushes (and runs) a command; `alreadyApplied` for one whose effect is already in the
    /// document (a CommandBatch). The caller has checked that it is not inert.
    void push(std::unique_ptr<DocumentCommand> command, bool alreadyApplied = false);
    /// Drops every step (new document).
    void clear();

    std::size_t budget() const { return m_budget; }
    /// Changes the budget (bytes, at least 1 MiB) and trims at once when over it.
    void setBudget(std::size_t bytes);
    /// Memory the steps hold now (the sum of their commands' memoryUsage()).
    std::size_t memoryUsage() const;
    /// Steps dropped to stay within the budget since the history was last cleared.
    int droppedSteps() const { return m_dropped; }
    /// True while the stack is being rebuilt (entries then neither run nor merge).
    bool isRebuilding() const { return m_rebuilding; }

Q_SIGNALS:
    /// Old steps were dropped; `total` since the last clear.
    void stepsDropped(int total);

private:
    void enforceBudget();
    void dropOldest(int count);

    Document *m_document;
    std::unique_ptr<QUndoStack> m_stack;
    std::size_t m_budget = kDefaultBudget;
    int m_dropped = 0;
    bool m_rebuilding = false;
};

} // namespace marionette
