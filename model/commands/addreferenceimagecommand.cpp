#include "addreferenceimagecommand.h"

#include "setreferenceimagecommand.h"

#include "model/document.h"
#include "model/documentedit.h"

#include <QCoreApplication>

namespace marionette {

AddReferenceImageCommand::AddReferenceImageCommand(Document *document, const ReferenceImage &image,
                                                   int index)
    : DocumentCommand(document), m_image(image)
{
    setText(QCoreApplication::translate("UndoCommands", "Add reference image %1").arg(image.name));
    if (m_image.id != 0 && document->referenceImage(m_image.id)) {
        refuse(QCoreApplication::translate("UndoCommands",
                                           "The document already has this reference image."));
        return;
    }
    if (m_image.decode().isNull()) {
        refuse(
            QCoreApplication::translate("UndoCommands", "%1 is not an image Marionette can read.")
                .arg(image.name));
        return;
    }
    const QString problem = SetReferenceImageCommand::validate(m_image);
    if (!problem.isEmpty()) {
        refuse(problem);
        return;
    }
    if (m_image.id == 0)
        m_image.id = document->allocateReferenceImageId();
    const int count = static_cast<int>(document->referenceImages().size());
    m_index = index < 0 || index > count ? count : index;
}

std::size_t AddReferenceImageCommand::memoryUsage() const
{
    return DocumentCommand::memoryUsage() + static_cast<std::size_t>(m_image.bytes.size());
}

void AddReferenceImageCommand::apply(DocumentEdit &edit)
{
    // The image is either in the document or in the command: move it across.
    if (document()->referenceImage(m_image.id))
        edit.removeReferenceImage(m_image.id, &m_image);
    else
        edit.insertReferenceImage(m_index, m_image);
}

} // namespace marionette
