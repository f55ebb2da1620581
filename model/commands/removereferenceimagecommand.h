#pragma once

#include "documentcommand.h"

#include "model/referenceimage.h"

namespace marionette {

/// Removes a reference sketch; undo puts it back at the same place in the list.
/// Refused when the document has no image with that id.
class RemoveReferenceImageCommand : public DocumentCommand
{
public:
    RemoveReferenceImageCommand(Document *document, std::uint32_t imageId);

    std::size_t memoryUsage() const override;

protected:
    void apply(DocumentEdit &edit) override;

private:
    ReferenceImage m_image;
    int m_index = 0;
};

} // namespace marionette
