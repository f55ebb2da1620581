#include "removereferenceimagecommand.h"

#include "model/document.h"

#include <QCoreApplication>

namespace marionette {

RemoveReferenceImageCommand::RemoveReferenceImageCommand(Document *document, std::uint32_t imageId)
    : DocumentCommand(document)
{
    const std::vector<ReferenceImage> &images = document->referenceImages();
    for (size_t i = 0; i < images.size(); ++i) {
        if (images[i].id == imageId) {
            m_image = images[i];
            m_index = static_cast<int>(i);
            setText(QCoreApplication::translate("UndoCommands", "Remove reference image %1")
                        .arg(m_image.name));
            return;
        }
    }
    refuse(QCoreApplication::translate("UndoCommands",
                                       "The reference image to remove does not exist."));
}

void RemoveReferenceImageCommand::redo()
{
    if (!isInert())
        document()->removeReferenceImage(m_image.id);
}

void RemoveReferenceImageCommand::undo()
{
    if (!isInert())
        document()->insertReferenceImage(m_index, m_image);
}

} // namespace marionette
