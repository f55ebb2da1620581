#include "setreferenceimagecommand.h"

#include "model/document.h"
#include "model/documentedit.h"

#include <QCoreApplication>

#include <cmath>

namespace marionette {

QString SetReferenceImageCommand::validate(const ReferenceImage &image)
{
    if (!std::isfinite(image.width) || !(image.width > 0.0))
        return QCoreApplication::translate("UndoCommands",
                                           "The width of a reference image must be positive.");
    if (!(image.opacity >= 0.0 && image.opacity <= 1.0))
        return QCoreApplication::translate(
            "UndoCommands", "The opacity of a reference image must lie between 0 and 1.");
    if (!std::isfinite(image.centre.x()) || !std::isfinite(image.centre.y()))
        return QCoreApplication::translate(
            "UndoCommands", "The position of a reference image must be finite numbers.");
    if (image.view != ReferenceView::Front && image.view != ReferenceView::Side &&
        image.view != ReferenceView::Top)
        return QCoreApplication::translate("UndoCommands", "Unknown reference view.");
    return {};
}

SetReferenceImageCommand::SetReferenceImageCommand(Document *document,
                                                   const ReferenceImage &newImage, int dragId)
    : DocumentCommand(document), m_dragId(dragId)
{
    const ReferenceImage *current = document->referenceImage(newImage.id);
    init(current ? *current : newImage, newImage);
}

void SetReferenceImageCommand::init(const ReferenceImage &oldImage, const ReferenceImage &newImage)
{
    setText(
        QCoreApplication::translate("UndoCommands", "Edit reference image %1").arg(newImage.name));
    if (!document()->referenceImage(newImage.id) || oldImage.id != newImage.id) {
        refuse(QCoreApplication::translate("UndoCommands",
                                           "The reference image to edit does not exist."));
        return;
    }
    const QString problem = validate(newImage);
    if (!problem.isEmpty()) {
        refuse(problem);
        return;
    }
    const bool placementChanges = oldImage.view != newImage.view ||
                                  oldImage.centre != newImage.centre ||
                                  oldImage.width != newImage.width;
    // Unlocking (or locking) in the same step is allowed: the lock guards against slips.
    if (oldImage.locked && newImage.locked && placementChanges) {
        refuse(QCoreApplication::translate("UndoCommands", "The reference image %1 is locked.")
                   .arg(oldImage.name));
        return;
    }
    m_stored = newImage;
    if (oldImage == newImage)
        markNoOp();
}

std::size_t SetReferenceImageCommand::memoryUsage() const
{
    return DocumentCommand::memoryUsage() + static_cast<std::size_t>(m_stored.bytes.size());
}

void SetReferenceImageCommand::apply(DocumentEdit &edit)
{
    edit.swapReferenceImage(m_stored);
}

int SetReferenceImageCommand::id() const
{
    return m_dragId != 0 ? static_cast<int>(CommandMergeId::SetReferenceImage) : -1;
}

bool SetReferenceImageCommand::mergeWith(const QUndoCommand *other)
{
    const auto *later = dynamic_cast<const SetReferenceImageCommand *>(other);
    if (!later || m_dragId == 0 || later->m_dragId != m_dragId || later->isInert() ||
        later->m_stored.id != m_stored.id)
        return false;
    // Both have run: this one keeps the value before both.
    const ReferenceImage *current = document()->referenceImage(m_stored.id);
    if (current && *current == m_stored)
        setObsolete(true);
    return true;
}

} // namespace marionette
