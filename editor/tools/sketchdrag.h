#pragma once

#include "model/referenceimage.h"

#include <QPointF>

#include <memory>

namespace marionette {

class Document;
class DocumentPreview;

/// Moving a reference sketch with the mouse (Alt+Shift+left drag in an orthographic view): the
/// sketch follows the cursor through a DocumentPreview, and the release lands one
/// SetReferenceImage command (Escape: nothing changes).
class SketchDrag
{
public:
    SketchDrag();
    ~SketchDrag();

    /// Starts dragging `image` of `document`, pressed at `planePoint` (view-plane coordinates).
    /// False when the document is busy with another drag.
    bool begin(Document *document, const ReferenceImage &image, const QPointF &planePoint);
    bool isActive() const;
    /// The cursor is now at `planePoint`.
    void moveTo(const QPointF &planePoint);
    /// Ends the drag as one undo step (nothing when the sketch did not move).
    void finish();
    /// Ends the drag, putting the sketch back.
    void cancel();

private:
    std::unique_ptr<DocumentPreview> m_preview;
    ReferenceImage m_start;
    QPointF m_press;
    QPointF m_offset;
};

} // namespace marionette
