#include "removereferenceimagecommand.h"

#include "model/document.h"
#include "model/documentedit.h"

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

std::size_t RemoveReferenceImageCommand::memoryUsage() const
{
    return DocumentCommand::memoryUsage() + static_cast<std::size_t>(m_image.bytes.size());
}

void RemoveReferenceImageCommand::apply(DocumentEdit &edit)
{
    // The image is either in the document or in the command: move it across.
    if (document()->referenceImage(m_image.id))
        edit.removeReferenceImage(m_image.id, &m_image);
    else
        edit.insertReferenceImage(m_index, m_image);
}

} // namespace marionette
