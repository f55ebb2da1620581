#pragma once

#include "documentcommand.h"

#include "model/referenceimage.h"

namespace marionette {

/// Changes a reference sketch: placement (view, centre, width), opacity, visibility, lock, or
/// its image. Commands on the same image with the same non-zero `dragId` merge (one drag or
/// slider move is one undo step). Refused when the image does not exist, the new values are
/// invalid (validate()), or the placement of a locked image would change.
class SetReferenceImageCommand : public DocumentCommand
{
public:
    /// Old values taken from the document (matched by newImage.id).
    SetReferenceImageCommand(Document *document, const ReferenceImage &newImage, int dragId = 0);
    /// Why `image` is not a valid reference image (translated): a width that is not a positive
    /// number, an opacity outside 0..1, a centre that is not finite. Empty when valid.
    static QString validate(const ReferenceImage &image);

    std::size_t memoryUsage() const override;

protected:
    void apply(DocumentEdit &edit) override;

public:
    int id() const override;
    bool mergeWith(const QUndoCommand *other) override;

private:
    void init(const ReferenceImage &oldImage, const ReferenceImage &newImage);

    ReferenceImage m_stored; // the value the document does not hold
    int m_dragId;
};

} // namespace marionette
