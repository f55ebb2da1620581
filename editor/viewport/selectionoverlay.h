#pragma once

#include "editor/application/editorstate.h"

#include <Qt3DCore/QEntity>

namespace Qt3DRender {
class QLayer;
}

namespace marionette {

class Document;
class GeometryEntity;
class PosedMesh;

/// The mesh selection as the views show it, on the posed mesh: in vertex mode every vertex is
/// a small dark dot and the selected ones are larger orange dots; in face mode the selected
/// faces are tinted orange. Nothing in joint mode.
class SelectionOverlay : public Qt3DCore::QEntity
{
    Q_OBJECT

public:
    SelectionOverlay(Qt3DRender::QLayer *layer, Qt3DCore::QNode *parent = nullptr);

    /// Rebuilds from the document's selection flags and the posed positions.
    void update(const Document *document, const PosedMesh &mesh, SelectionMode mode);

private:
    GeometryEntity *m_dots;
    GeometryEntity *m_selectedDots;
    GeometryEntity *m_faces;
};

} // namespace marionette
