#include "documentcommand.h"

#include "model/document.h"
#include "model/documentedit.h"
#include "model/undohistory.h"

#include <QCoreApplication>

namespace marionette {

DocumentCommand::DocumentCommand(Document *document) : m_document(document) {}

void DocumentCommand::redo()
{
    run(true);
}

void DocumentCommand::undo()
{
    run(false);
}

void DocumentCommand::run(bool forward)
{
    Q_UNUSED(forward);
    if (m_inert || !m_document)
        return;
    // Undo or redo pressed in the middle of a drag: the drag gives way (its preview reverts).
    m_document->cancelInteraction();
    DocumentEdit edit(*m_document);
    apply(edit);
}

std::size_t DocumentCommand::memoryUsage() const
{
    return sizeof(*this) + static_cast<std::size_t>(text().size()) * sizeof(QChar);
}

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
    Document *document = command->document();
    if (command->isInert() || !document) {
        if (error)
            *error = command->errorString();
        return false;
    }
    if (document->isInteracting()) {
        if (error)
            *error = QCoreApplication::translate("UndoCommands",
                                                 "Finish the current drag or stroke first.");
        return false;
    }
    document->history()->push(std::move(command));
    return true;
}

} // namespace marionette
