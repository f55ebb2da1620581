#pragma once

#include <QString>
#include <QUndoCommand>

#include <cstddef>
#include <memory>

namespace marionette {

class Document;
class DocumentEdit;

/// QUndoCommand::id() of the commands that merge (QUndoStack only merges equal ids).
enum class CommandMergeId : int { MoveJoint = 1, SetWeights, SetPose, SetReferenceImage };

/// Base of every Marionette undo command: the document it edits and, when its constructor
/// refused the edit, the (translated) reason. A refused command and one that would change nothing
/// are inert: obsolete (QUndoStack drops them without running them) and redo()/undo() do nothing.
///
/// Redo and undo share one path: both open one DocumentEdit (one transaction, one notification)
/// and call apply(), which swaps the command's stored state with the document's (Tiled's swap
/// style). Running apply() twice leaves the document as it was, so redo and undo cannot drift
/// apart. Use pushCommand() to push one.
class DocumentCommand : public QUndoCommand
{
public:
    Document *document() const { return m_document; }
    /// Why the constructor refused the edit, empty when it was accepted (or is a mere no-op).
    QString errorString() const { return m_error; }
    /// True when the constructor refused the edit (errorString() says why).
    bool isRefused() const { return !m_error.isEmpty(); }
    /// True when the command does nothing (refused, or nothing would change).
    bool isInert() const { return m_inert; }

    void redo() final;
    void undo() final;

    /// Bytes this step keeps alive (what the undo history's memory budget counts). The default
    /// is the object itself; commands holding meshes or weight arrays add them.
    virtual std::size_t memoryUsage() const;

protected:
    explicit DocumentCommand(Document *document);
    /// Exchanges the command's stored state with the document's (redo and undo alike).
    virtual void apply(DocumentEdit &edit) = 0;
    /// Marks the command refused with `reason`; it becomes inert.
    void refuse(const QString &reason);
    /// Marks the command as changing nothing; it becomes inert.
    void markNoOp();

private:
    friend class CompositeCommand;
    /// Runs the command inside one transaction; `forward` is false for undo (only composites,
    /// whose children must unwind in reverse, care).
    virtual void run(bool forward);

    Document *m_document;
    QString m_error;
    bool m_inert = false;
};

/// Pushes `command` onto its document's undo history (which runs it) unless it is inert or the
/// document is in the middle of a preview (a tool's drag). Returns true when it was pushed;
/// otherwise false, with the refusal reason in `*error` (empty for a no-op). Unlike
/// QUndoStack::push() of an obsolete command, an inert one leaves the redo history alone.
bool pushCommand(std::unique_ptr<DocumentCommand> command, QString *error = nullptr);

} // namespace marionette
