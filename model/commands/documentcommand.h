#pragma once

#include <QString>
#include <QUndoCommand>

#include <memory>

namespace marionette {

class Document;

/// QUndoCommand::id() of the commands that merge (QUndoStack only merges equal ids).
enum class CommandMergeId : int { MoveJoint = 1, SetWeights, SetPose, SetReferenceImage };

/// Base of every Marionette undo command: the document it edits and, when its constructor
/// refused the edit, the (translated) reason. A refused command and one that would change nothing
/// are inert: obsolete (QUndoStack drops them without running them) and redo()/undo() do nothing.
/// Use pushCommand() to push one: it also keeps the redo history when the command is inert.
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

protected:
    explicit DocumentCommand(Document *document, QUndoCommand *parent = nullptr);
    /// Marks the command refused with `reason`; it becomes inert.
    void refuse(const QString &reason);
    /// Marks the command as changing nothing; it becomes inert.
    void markNoOp();

private:
    Document *m_document;
    QString m_error;
    bool m_inert = false;
};

/// Pushes `command` onto its document's undo stack (which runs redo()) unless it is inert.
/// Returns true when it was pushed; otherwise false, with the refusal reason in `*error` (empty
/// for a no-op). Unlike QUndoStack::push() of an obsolete command, an inert one leaves the redo
/// history alone.
bool pushCommand(std::unique_ptr<DocumentCommand> command, QString *error = nullptr);

} // namespace marionette
