#include "undohistory.h"

#include "document.h"

#include "commands/documentcommand.h"

#include <QUndoStack>

#include <algorithm>
#include <vector>

namespace marionette {

namespace {

/// One step on the QUndoStack: runs its shared command. Sharing (instead of the stack owning
/// the command) is what lets UndoHistory rebuild the stack without the oldest steps.
class HistoryEntry : public QUndoCommand
{
public:
    HistoryEntry(UndoHistory *history, std::shared_ptr<DocumentCommand> command, bool skipRedo)
        : m_history(history), m_command(std::move(command)), m_skipRedo(skipRedo)
    {
        setText(m_command->text());
    }

    const std::shared_ptr<DocumentCommand> &command() const { return m_command; }

    void redo() override
    {
        if (m_history->isRebuilding())
            return;
        if (m_skipRedo) {
            m_skipRedo = false;
            return;
        }
        m_command->redo();
    }
    void undo() override
    {
        if (!m_history->isRebuilding())
            m_command->undo();
    }
    int id() const override { return m_history->isRebuilding() ? -1 : m_command->id(); }
    bool mergeWith(const QUndoCommand *other) override
    {
        const auto *entry = dynamic_cast<const HistoryEntry *>(other);
        if (!entry || !m_command->mergeWith(entry->m_command.get()))
            return false;
        setText(m_command->text());
        setObsolete(m_command->isObsolete());
        return true;
    }

private:
    UndoHistory *m_history;
    std::shared_ptr<DocumentCommand> m_command;
    bool m_skipRedo;
};

} // namespace

UndoHistory::UndoHistory(Document *document)
    : QObject(document), m_document(document), m_stack(std::make_unique<QUndoStack>())
{
    connect(m_stack.get(), &QUndoStack::cleanChanged, this, [this] {
        if (!m_rebuilding)
            m_document->historyCleanChanged();
    });
}

UndoHistory::~UndoHistory() = default;

void UndoHistory::push(std::unique_ptr<DocumentCommand> command, bool alreadyApplied)
{
    if (!command)
        return;
    m_stack->push(new HistoryEntry(this, std::shared_ptr<DocumentCommand>(std::move(command)),
                                   alreadyApplied));
    enforceBudget();
}

void UndoHistory::clear()
{
    m_stack->clear();
    if (m_dropped != 0) {
        m_dropped = 0;
        Q_EMIT stepsDropped(0);
    }
}

void UndoHistory::setBudget(std::size_t bytes)
{
    m_budget = std::max<std::size_t>(bytes, std::size_t(1) << 20);
    enforceBudget();
}

std::size_t UndoHistory::memoryUsage() const
{
    std::size_t total = 0;
    for (int i = 0; i < m_stack->count(); ++i) {
        if (const auto *entry = dynamic_cast<const HistoryEntry *>(m_stack->command(i)))
            total += entry->command()->memoryUsage();
    }
    return total;
}

void UndoHistory::enforceBudget()
{
    const int count = m_stack->count();
    if (count <= 1)
        return;
    std::vector<std::size_t> sizes(count);
    std::size_t total = 0;
    for (int i = 0; i < count; ++i) {
        const auto *entry = dynamic_cast<const HistoryEntry *>(m_stack->command(i));
        sizes[i] = entry ? entry->command()->memoryUsage() : 0;
        total += sizes[i];
    }
    // Never drop the step that brings the document to its current state, nor a redo step.
    const int keepFrom = std::max(0, m_stack->index() - 1);
    int drop = 0;
    while (total > m_budget && drop < keepFrom)
        total -= sizes[drop++];
    if (drop > 0)
        dropOldest(drop);
}

void UndoHistory::dropOldest(int count)
{
    const int total = m_stack->count();
    const int index = m_stack->index();
    const int clean = m_stack->cleanIndex();
    std::vector<std::shared_ptr<DocumentCommand>> kept;
    kept.reserve(total - count);
    for (int i = count; i < total; ++i) {
        const auto *entry = static_cast<const HistoryEntry *>(m_stack->command(i));
        kept.push_back(entry->command());
    }
    m_rebuilding = true;
    m_stack->clear();
    // Entries do nothing while rebuilding: the document already is in its current state.
    if (clean == count)
        m_stack->setClean();
    for (int i = 0; i < static_cast<int>(kept.size()); ++i) {
        m_stack->push(new HistoryEntry(this, kept[i], false));
        if (clean == count + i + 1)
            m_stack->setClean();
    }
    for (int i = total; i > index; --i)
        m_stack->undo();
    if (clean < count)
        m_stack->resetClean(); // the saved state was dropped: never clean again until saved
    m_rebuilding = false;
    m_document->historyCleanChanged();
    m_dropped += count;
    Q_EMIT stepsDropped(m_dropped);
}

} // namespace marionette
