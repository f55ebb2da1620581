#pragma once

#include "changeevent.h"
#include "documentcontent.h"

#include <QObject>
#include <QString>

#include <memory>

class QUndoStack;

namespace marionette {

class DocumentCommand;
class DocumentEdit;
class DocumentPreview;
class UndoHistory;

/// The open project: its content, its undo history and its file. Views read it and listen to
/// changed(). Nothing outside a transaction can change it: undo commands (model/commands/) apply
/// themselves inside a DocumentEdit, tools preview through a DocumentPreview, selection goes
/// through DocumentSelection. Each transaction emits exactly one changed() listing the parts it
/// touched (Tiled's rule: one user action, one notification).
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

    /// The undo history (commands, memory budget). Push through pushCommand() or history().
    UndoHistory *history() const { return m_history.get(); }
    /// The Qt stack behind history(), for QUndoView and the undo/redo actions.
    QUndoStack *undoStack() const;

    QString filePath() const { return m_filePath; }
    void setFilePath(const QString &path);
    /// True when there are edits since the last save/load.
    bool isModified() const;
    /// Marks the current state as saved.
    void markSaved();

    /// Replaces everything (new, open, recover) and clears the undo history. An open preview is
    /// cancelled first.
    void resetContent(DocumentContent content, const QString &filePath = QString());
    /// The same without copying the mesh (OpenMesh meshes have no move constructor, so a
    /// DocumentContent passed by value costs a deep copy): what opening a file uses.
    void resetContent(std::unique_ptr<DocumentContent> content,
                      const QString &filePath = QString());

    /// True while a tool's drag or stroke previews an edit (a DocumentPreview is open). Undo,
    /// redo, save, open and modal dialogs wait until it ends; pushCommand() refuses meanwhile.
    bool isInteracting() const { return m_preview != nullptr; }
    /// Ends an open preview by reverting it (undo pressed mid-drag, document replaced). The tool
    /// that owned it finds its preview inactive and stops.
    void cancelInteraction();

    /// A reference-image id never used in this document.
    std::uint32_t allocateReferenceImageId();

    /// Canonical byte dump of the whole content (every element, property and field, floats as
    /// bits; derived vertex/face normals excluded): equal fingerprints mean equal documents.
    /// For tests and change detection. Also available for a bare content (static overload).
    QByteArray fingerprint() const { return fingerprint(*m_content); }
    static QByteArray fingerprint(const DocumentContent &content);

Q_SIGNALS:
    /// One per transaction, after it ended.
    void changed(const marionette::ChangeEvent &event);
    void filePathChanged(const QString &path);
    void modifiedChanged(bool modified);
    /// A preview began (true) or ended (false).
    void interactionChanged(bool interacting);

private:
    friend class DocumentEdit;
    friend class DocumentPreview;
    friend class UndoHistory;

    /// Called by DocumentEdit: opens a (possibly nested) transaction.
    void beginEdit();
    /// Called by DocumentEdit: adds to the pending notification.
    void noteChange(ChangeEvent::Parts parts, std::span<const JointId> joints,
                    std::span<const int> vertices);
    /// Called by DocumentEdit: closes a transaction; the outermost one emits changed().
    void endEdit();
    void setPreview(DocumentPreview *preview);
    void historyCleanChanged();

    /// Never null. Held by pointer so a freshly read content is taken over without a copy.
    std::unique_ptr<DocumentContent> m_content;
    std::unique_ptr<UndoHistory> m_history;
    QString m_filePath;
    std::uint32_t m_nextReferenceImageId = 1;

    int m_editDepth = 0;
    ChangeEvent m_pending;
    bool m_pendingAllJoints = false;
    bool m_pendingAllVertices = false;
    DocumentPreview *m_preview = nullptr;
    bool m_modified = false;
};

} // namespace marionette
