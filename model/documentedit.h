#pragma once

#include "changeevent.h"
#include "documentcontent.h"
#include "meshgeometry.h"
#include "skininfluences.h"

#include <OpenMesh/Core/Geometry/VectorT.hh>

#include <cstdint>
#include <span>
#include <vector>

namespace marionette {

class Document;

/// One transaction on a Document, and the only way to change its content. Changes take effect
/// at once (so a command can read what the previous one left); the notification is a single
/// Document::changed() when the outermost transaction ends, listing every part touched.
///
/// Most mutators swap: the value passed in and the document's exchange places, so calling the
/// same mutator again with the same variable undoes it. That is how commands share one apply
/// path for redo and undo (Tiled's swap style): they cannot drift apart.
///
/// Only commands (DocumentCommand), previews (DocumentPreview) and the selection
/// (DocumentSelection) open transactions; views never do.
class DocumentEdit
{
public:
    ~DocumentEdit();
    DocumentEdit(const DocumentEdit &) = delete;
    DocumentEdit &operator=(const DocumentEdit &) = delete;

    Document &document() const { return m_document; }
    const DocumentContent &content() const;

    /// Adds parts to the notification (for joints/vertices an empty list means "all").
    void touch(ChangeEvent::Parts parts, std::span<const JointId> joints = {},
               std::span<const int> vertices = {});

    // --- Rig ---
    /// Exchanges the whole rig (every joint part).
    void swapRig(Rig &rig);
    /// Exchanges existing joints (matched by id) with `joints`; `parts` says what differs. A
    /// joint whose new parent would be invalid is left alone (and stays in `joints`).
    void swapJoints(std::vector<RigJoint> &joints, ChangeEvent::Parts parts);
    /// Sets existing joints (previews).
    void setJoints(std::span<const RigJoint> joints, ChangeEvent::Parts parts);

    // --- Weights (source vertices; their duplicate corner vertices follow) ---
    void swapWeights(std::span<const int> vertices, std::span<SkinInfluences> weights);
    void setWeights(std::span<const int> vertices, std::span<const SkinInfluences> weights);
    /// Exchanges every vertex's weights (`weights` must have n_vertices() entries, or be empty
    /// to stand for "no weights property").
    void swapAllWeights(std::vector<SkinInfluences> &weights);

    // --- Mesh ---
    /// Exchanges the mesh, its groups and materials (cheap: OpenMesh arrays are swapped).
    void swapMesh(Mesh &mesh, std::vector<MeshGroup> &groups, std::vector<Material> &materials);
    /// Exchanges positions and every normal (same element counts; false when they do not fit).
    bool swapGeometry(MeshGeometry &geometry);
    /// Sets some vertex positions (previews; normals are not recomputed).
    void setPoints(std::span<const int> vertices, std::span<const OpenMesh::Vec3f> points);
    /// Exchanges groups and materials (same mesh).
    void swapGroupsAndMaterials(std::vector<MeshGroup> &groups, std::vector<Material> &materials);

    // --- Selection (the MS3D selected flags) ---
    /// Mutable per-vertex / per-face MS3D flags; touches Selection.
    std::span<std::uint8_t> vertexFlags();
    std::span<std::uint16_t> faceFlags();

    // --- The rest of the content ---
    void swapAnimation(Animation &animation);
    void swapReferenceImage(ReferenceImage &image);
    void insertReferenceImage(int index, const ReferenceImage &image);
    /// Removes the image with this id; its index before removal, or -1.
    int removeReferenceImage(std::uint32_t id, ReferenceImage *removed = nullptr);
    void swapHanimInfo(QString &templateName, bool &inHanimFrame, double &unitsPerMetre);
    void swapMs3dModelInfo(Ms3dModelInfo &info);

private:
    friend class Document;
    friend class DocumentCommand;
    friend class CompositeCommand;
    friend class CommandBatch;
    friend class DocumentPreview;
    friend class DocumentSelection;

    explicit DocumentEdit(Document &document);
    DocumentContent &mutableContent() const;
    void syncDuplicateWeights();

    Document &m_document;
};

} // namespace marionette
