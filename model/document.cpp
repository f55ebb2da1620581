#include "document.h"

#include "documentedit.h"
#include "documentpreview.h"
#include "undohistory.h"

#include <QUndoStack>

#include <algorithm>

namespace marionette {

Document::Document(QObject *parent)
    : QObject(parent), m_content(std::make_unique<DocumentContent>()),
      m_history(std::make_unique<UndoHistory>(this))
{}

Document::~Document()
{
    if (m_preview)
        m_preview->detach();
    // Commands may refer to the document while being destroyed: clear them first.
    m_history->clear();
}

QUndoStack *Document::undoStack() const
{
    return m_history->stack();
}

const ReferenceImage *Document::referenceImage(std::uint32_t id) const
{
    for (const ReferenceImage &image : m_content->referenceImages) {
        if (image.id == id)
            return &image;
    }
    return nullptr;
}

void Document::setFilePath(const QString &path)
{
    if (path == m_filePath)
        return;
    m_filePath = path;
    Q_EMIT filePathChanged(path);
}

bool Document::isModified() const
{
    return m_modified;
}

void Document::markSaved()
{
    m_history->stack()->setClean();
}

void Document::historyCleanChanged()
{
    const bool modified = !m_history->stack()->isClean();
    if (modified == m_modified)
        return;
    m_modified = modified;
    Q_EMIT modifiedChanged(modified);
}

void Document::resetContent(DocumentContent content, const QString &filePath)
{
    resetContent(std::make_unique<DocumentContent>(std::move(content)), filePath);
}

void Document::resetContent(std::unique_ptr<DocumentContent> content, const QString &filePath)
{
    cancelInteraction();
    m_history->clear();
    {
        DocumentEdit edit(*this);
        m_content = content ? std::move(content) : std::make_unique<DocumentContent>();
        m_nextReferenceImageId = 1;
        for (const ReferenceImage &image : m_content->referenceImages)
            m_nextReferenceImageId = std::max(m_nextReferenceImageId, image.id + 1);
        edit.touch(ChangeEvent::Everything);
    }
    setFilePath(filePath);
    m_modified = true; // force the signal: listeners reset their "modified" view
    historyCleanChanged();
    if (m_modified) {
        m_modified = false;
        Q_EMIT modifiedChanged(false);
    }
}

void Document::cancelInteraction()
{
    if (m_preview)
        m_preview->cancel();
}

void Document::setPreview(DocumentPreview *preview)
{
    if (m_preview == preview)
        return;
    m_preview = preview;
    Q_EMIT interactionChanged(preview != nullptr);
}

std::uint32_t Document::allocateReferenceImageId()
{
    return m_nextReferenceImageId++;
}

void Document::beginEdit()
{
    if (m_editDepth++ == 0) {
        m_pending = ChangeEvent{};
        m_pendingAllJoints = false;
        m_pendingAllVertices = false;
    }
}

void Document::noteChange(ChangeEvent::Parts parts, std::span<const JointId> joints,
                          std::span<const int> vertices)
{
    m_pending.parts |= parts;
    // An empty list means "all": once a transaction says "all", later lists add nothing.
    if (parts & ChangeEvent::kJointParts) {
        if (joints.empty())
            m_pendingAllJoints = true;
        else if (!m_pendingAllJoints)
            m_pending.joints.insert(m_pending.joints.end(), joints.begin(), joints.end());
    }
    if (parts & (ChangeEvent::Weights | ChangeEvent::MeshGeometry)) {
        if (vertices.empty())
            m_pendingAllVertices = true;
        else if (!m_pendingAllVertices)
            m_pending.vertices.insert(m_pending.vertices.end(), vertices.begin(), vertices.end());
    }
}

void Document::endEdit()
{
    if (--m_editDepth > 0)
        return;
    if (!m_pending.parts)
        return;
    ChangeEvent event = std::move(m_pending);
    m_pending = ChangeEvent{};
    if (m_pendingAllJoints)
        event.joints.clear();
    else {
        std::sort(event.joints.begin(), event.joints.end());
        event.joints.erase(std::unique(event.joints.begin(), event.joints.end()),
                           event.joints.end());
    }
    if (m_pendingAllVertices)
        event.vertices.clear();
    else {
        std::sort(event.vertices.begin(), event.vertices.end());
        event.vertices.erase(std::unique(event.vertices.begin(), event.vertices.end()),
                             event.vertices.end());
    }
    Q_EMIT changed(event);
}

} // namespace marionette
