#pragma once

#include "documentcommand.h"

#include <memory>
#include <vector>

namespace marionette {

/// Several commands as one undo step, in one transaction: redo runs them in order, undo in
/// reverse. Built by CommandBatch (each child computed against what the previous one left).
class CompositeCommand : public DocumentCommand
{
public:
    CompositeCommand(Document *document, const QString &text,
                     std::vector<std::unique_ptr<DocumentCommand>> children);

    int childCommandCount() const { return static_cast<int>(m_children.size()); }
    const DocumentCommand *childCommand(int index) const { return m_children[index].get(); }
    std::size_t memoryUsage() const override;

protected:
    void apply(DocumentEdit &edit) override;

private:
    void run(bool forward) override;

    std::vector<std::unique_ptr<DocumentCommand>> m_children;
};

/// Builds one undo step out of several edits (a mirrored rename, deleting three joints, a drop
/// of several joints in the outliner): add() applies each command at once, so the next one is
/// built against the state it left, inside one open transaction; push() puts the whole on the
/// history as one step. A batch that is destroyed without push() puts everything back.
class CommandBatch
{
public:
    CommandBatch(Document *document, const QString &text);
    ~CommandBatch();
    CommandBatch(const CommandBatch &) = delete;
    CommandBatch &operator=(const CommandBatch &) = delete;

    /// Applies `command` now. False (with its reason in `*error`, empty for a no-op) when it is
    /// inert or the document is busy with a preview.
    bool add(std::unique_ptr<DocumentCommand> command, QString *error = nullptr);
    bool isEmpty() const { return m_children.empty(); }
    /// Pushes what was added as one step (a lone command as itself). False when empty.
    bool push();

private:
    void rollBack();

    Document *m_document;
    QString m_text;
    std::vector<std::unique_ptr<DocumentCommand>> m_children;
    std::unique_ptr<DocumentEdit> m_edit;
};

} // namespace marionette
