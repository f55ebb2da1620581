#pragma once

#include "documentcommand.h"

#include "model/referenceimage.h"

namespace marionette {

/// Adds a reference sketch. An image without an id gets a fresh one (imageId(), the same on
/// every redo). Refused when the bytes are not a readable image or the placement is invalid
/// (see SetReferenceImageCommand::validate()).
class AddReferenceImageCommand : public DocumentCommand
{
public:
    /// Inserts at `index` in the document's list (-1: at the end, drawn on top).
    AddReferenceImageCommand(Document *document, const ReferenceImage &image, int index = -1);

    std::uint32_t imageId() const { return m_image.id; }

    std::size_t memoryUsage() const override;

protected:
    void apply(DocumentEdit &edit) override;

private:
    ReferenceImage m_image;
    int m_index = 0;
};

} // namespace marionette
