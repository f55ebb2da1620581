#pragma once

#include "changeevent.h"
#include "documentcontent.h"
#include "meshgeometry.h"
#include "skininfluences.h"

#include <QObject>
#include <QString>

#include <memory>
#include <span>
#include <utility>
#include <vector>

class QUndoStack;

namespace marionette {

/// The open project: its content, its undo stack and its file. Views read it and listen to
/// changed(); only undo commands (model/commands/) call the mutators below, so undo and redo take
/// the same path (Tiled's rule). Every mutator emits exactly one changed().
class Document : public QObject
{
    Q_OBJECT

public:
    explicit Document(QObject *parent = nullptr);
    ~Document() override;

    const DocumentContent &content() const { return *m_content; }
    const Mesh &mesh() const { return m_content->mesh; }
    const Rig &rig() const { return m_content->rig; }
    const std::vector<ReferenceImage> &referenceImages() const
    {
        return m_content->referenceImages;
    }
    /// Reference image with this id, or nullptr.
    const ReferenceImage *referenceImage(std::uint32_t id) const;
    QUndoStack *undoStack() const { return m_undoStack.get(); }

    QString filePath() const { return m_filePath; }
    void setFilePath(const QString &path);
    /// True when there are edits since the last save/load (the undo stack is not clean).
    bool isModified() const;
    /// Marks the current state as saved.
    void markSaved();

    /// Replaces everything (new, open, recover) and clears the undo history.
    void resetContent(DocumentContent content, const QString &filePath = QString());
    /// The same without copying the mesh (OpenMesh meshes have no move constructor, so a
    /// DocumentContent passed by value costs a deep copy): what opening a file uses.
    void resetContent(std::unique_ptr<DocumentContent> content,
                      const QString &filePath = QString());

    // --- Mutators: for commands only. ---
    /// Swaps the mesh, its groups and materials with the given ones (cheap; undo swaps back).
    void swapMesh(Mesh &mesh, std::vector<MeshGroup> &groups, std::vector<Material> &materials);
    /// Replaces positions and normals (same element counts); false if they do not fit.
    bool setMeshGeometry(const MeshGeometry &geometry);
    void setRig(const Rig &rig);
    /// Replaces the data of existing joints (matched by id). `parts` says what changed.
    void setJoints(std::span<const RigJoint> joints, ChangeEvent::Parts parts);
    /// Sets the weights of (source) vertices; duplicates made for non-manifold faces follow.
    void setWeights(std::span<const int> vertices, std::span<const SkinInfluences> weights);
    /// Sets every vertex's weights (size must be n_vertices()).
    void setAllWeights(std::span<const SkinInfluences> weights);
    void setAnimation(const Animation &animation);
    void insertReferenceImage(int index, const ReferenceImage &image);
    void removeReferenceImage(std::uint32_t id);
    void setReferenceImage(const ReferenceImage &image);
    /// A reference-image id never used in this document.
    std::uint32_t allocateReferenceImageId();
    void setHanimInfo(const QString &templateName, bool inHanimFrame, double unitsPerMetre);
    void setMs3dModelInfo(const Ms3dModelInfo &info);

    /// Canonical byte dump of the whole content (every element, property and field, floats as
    /// bits; derived vertex/face normals excluded): equal fingerprints mean equal documents.
    /// For tests and change detection. Also available for a bare content (static overload).
    QByteArray fingerprint() const { return fingerprint(*m_content); }
    static QByteArray fingerprint(const DocumentContent &content);

Q_SIGNALS:
    void changed(const marionette::ChangeEvent &event);
    void filePathChanged(const QString &path);
    void modifiedChanged(bool modified);

private:
    void emitChanged(ChangeEvent::Parts parts, std::vector<JointId> joints = {},
                     std::vector<int> vertices = {});
    void syncDuplicateWeights();

    /// Never null. Held by pointer so a freshly read content is taken over without a copy.
    std::unique_ptr<DocumentContent> m_content;
    std::unique_ptr<QUndoStack> m_undoStack;
    QString m_filePath;
    std::uint32_t m_nextReferenceImageId = 1;
};

} // namespace marionette
