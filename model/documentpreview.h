#pragma once

#include "changeevent.h"
#include "meshgeometry.h"
#include "referenceimage.h"
#include "rigjoint.h"
#include "skininfluences.h"

#include <OpenMesh/Core/Geometry/VectorT.hh>

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>

namespace marionette {

class Document;
class DocumentCommand;

/// A tool's live preview of one edit (a joint drag, a brush stroke, a sketch drag): it changes
/// the document as the mouse moves, outside the undo history, and ends either as exactly one
/// undo command (commit) or as a clean revert. It remembers the original of everything it
/// touches, so reverting is exact. Only one preview is open per document; while it is, the
/// document is "interacting" (Document::isInteracting(): undo, redo, save, open and dialogs
/// wait). The document may cancel it (undo pressed mid-drag, new content): the preview then
/// turns inactive and its setters do nothing.
class DocumentPreview
{
public:
    /// Opens a preview; inactive when the document already has one (or is null).
    explicit DocumentPreview(Document *document);
    /// Reverts when still active.
    ~DocumentPreview();
    DocumentPreview(const DocumentPreview &) = delete;
    DocumentPreview &operator=(const DocumentPreview &) = delete;

    bool isActive() const { return m_document != nullptr; }
    Document *document() const { return m_document; }

    /// Each setter is one transaction (one Document::changed()).
    void setJoints(std::span<const RigJoint> joints, ChangeEvent::Parts parts);
    void setWeights(std::span<const int> vertices, std::span<const SkinInfluences> weights);
    void setPoints(std::span<const int> vertices, std::span<const OpenMesh::Vec3f> points);
    void setReferenceImage(const ReferenceImage &image);

    /// Puts back everything the preview changed and ends it.
    void revert();
    using CommandFactory = std::function<std::unique_ptr<DocumentCommand>()>;
    /// Puts everything back, builds the command against that original state and pushes it,
    /// all in one transaction (listeners see one change from the original to the result), then
    /// ends the preview. False (with the reason in `*error`, empty for a no-op) when the command
    /// was refused or changes nothing: the document is then as before the preview.
    bool commit(const CommandFactory &makeCommand, QString *error = nullptr);

private:
    friend class Document;
    /// Called by the document: revert and end (see Document::cancelInteraction()).
    void cancel();
    /// Called by a dying document: forget it without touching it.
    void detach();
    /// Restores the originals inside the caller's transaction.
    void restore();
    void end();

    Document *m_document = nullptr;
    std::unordered_map<std::uint32_t, RigJoint> m_joints; // by JointId value
    ChangeEvent::Parts m_jointParts;
    std::unordered_map<int, SkinInfluences> m_weights;
    std::unordered_map<int, OpenMesh::Vec3f> m_points;
    std::unordered_map<std::uint32_t, ReferenceImage> m_images;
};

} // namespace marionette
