#include "compositecommand.h"

#include "model/document.h"
#include "model/documentedit.h"
#include "model/undohistory.h"

#include <QCoreApplication>

namespace marionette {

CompositeCommand::CompositeCommand(Document *document, const QString &text,
                                   std::vector<std::unique_ptr<DocumentCommand>> children)
    : DocumentCommand(document), m_children(std::move(children))
{
    setText(text);
    if (m_children.empty())
        markNoOp();
}

std::size_t CompositeCommand::memoryUsage() const
{
    std::size_t total = DocumentCommand::memoryUsage();
    for (const auto &child : m_children)
        total += child->memoryUsage();
    return total;
}

void CompositeCommand::apply(DocumentEdit &edit)
{
    Q_UNUSED(edit); // run() drives the children
}

void CompositeCommand::run(bool forward)
{
    if (isInert() || !document())
        return;
    document()->cancelInteraction();
    DocumentEdit edit(*document());
    if (forward) {
        for (auto &child : m_children)
            child->run(true);
    } else {
        for (auto it = m_children.rbegin(); it != m_children.rend(); ++it)
            (*it)->run(false);
    }
}

CommandBatch::CommandBatch(Document *document, const QString &text)
    : m_document(document), m_text(text)
{}

CommandBatch::~CommandBatch()
{
    rollBack();
}

bool CommandBatch::add(std::unique_ptr<DocumentCommand> command, QString *error)
{
    if (error)
        error->clear();
    if (!command || !m_document)
        return false;
    if (command->isInert()) {
        if (error)
            *error = command->errorString();
        return false;
    }
    if (m_document->isInteracting()) {
        if (error)
            *error = QCoreApplication::translate("UndoCommands",
                                                 "Finish the current drag or stroke first.");
        return false;
    }
    if (!m_edit)
        m_edit.reset(new DocumentEdit(*m_document));
    command->redo();
    m_children.push_back(std::move(command));
    return true;
}

bool CommandBatch::push()
{
    if (m_children.empty()) {
        m_edit.reset();
        return false;
    }
    std::unique_ptr<DocumentCommand> step;
    if (m_children.size() == 1)
        step = std::move(m_children.front());
    else
        step = std::make_unique<CompositeCommand>(m_document, m_text, std::move(m_children));
    m_children.clear();
    m_document->history()->push(std::move(step), true);
    m_edit.reset(); // the one notification for the whole batch
    return true;
}

void CommandBatch::rollBack()
{
    for (auto it = m_children.rbegin(); it != m_children.rend(); ++it)
        (*it)->undo();
    m_children.clear();
    m_edit.reset();
}

} // namespace marionette
