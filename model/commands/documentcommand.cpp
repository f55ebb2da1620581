#include "documentcommand.h"

#include "model/document.h"

#include <QUndoStack>

namespace marionette {

DocumentCommand::DocumentCommand(Document *document, QUndoCommand *parent)
    : QUndoCommand(parent), m_document(document)
{}

void DocumentCommand::refuse(const QString &reason)
{
    m_error = reason;
    markNoOp();
}

void DocumentCommand::markNoOp()
{
    m_inert = true;
    setObsolete(true);
}

bool pushCommand(std::unique_ptr<DocumentCommand> command, QString *error)
{
    if (error)
        error->clear();
    if (!command)
        return false;
    if (command->isInert() || !command->document()) {
        if (error)
            *error = command->errorString();
        return false;
    }
    command->document()->undoStack()->push(command.release());
    return true;
}

} // namespace marionette
