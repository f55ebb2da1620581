#pragma once

#include "model/jointid.h"

#include <QAbstractItemModel>
#include <QHash>
#include <QIcon>

class QTimer;

#include <vector>

namespace marionette {

class Document;
class EditorState;
struct ChangeEvent;

/// The rig as a tree (by parent) for the outliner: columns joint name, H-Anim name, vertex count
/// and weight lock, an icon per joint type. Editing a name renames the joint (RenameJointCommand);
/// editing the H-Anim name sets it (SetJointPropertiesCommand); dropping joints on another
/// reparents them (ReparentJointCommand; cycles refused), on the empty area makes them roots. Every
/// edit is one undo step; refusals are reported through editRefused().
class OutlinerModel : public QAbstractItemModel
{
    Q_OBJECT

public:
    /// Vertices: how many vertices the joint influences. Lock: the weight brush and the weight
    /// tools leave the joint's weights alone (a check box).
    enum Column { NameColumn, HanimNameColumn, VerticesColumn, LockColumn, ColumnCount };
    /// MIME type of dragged joints: their ids, one per line.
    static QString mimeType();

    /// Edits go through `state` (mirror mode applies to renames).
    explicit OutlinerModel(EditorState *state, QObject *parent = nullptr);

    JointId jointAt(const QModelIndex &index) const;
    QModelIndex indexOf(JointId id, int column = NameColumn) const;

    QModelIndex index(int row, int column, const QModelIndex &parent = {}) const override;
    QModelIndex parent(const QModelIndex &child) const override;
    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

    Qt::DropActions supportedDragActions() const override;
    Qt::DropActions supportedDropActions() const override;
    QStringList mimeTypes() const override;
    QMimeData *mimeData(const QModelIndexList &indexes) const override;
    bool canDropMimeData(const QMimeData *data, Qt::DropAction action, int row, int column,
                         const QModelIndex &parent) const override;
    bool dropMimeData(const QMimeData *data, Qt::DropAction action, int row, int column,
                      const QModelIndex &parent) override;

    /// Reparents `joints` under `newParent` (invalid: make them roots) as one undo step; false
    /// (and editRefused) when any move is impossible.
    bool reparent(const std::vector<JointId> &joints, JointId newParent);

Q_SIGNALS:
    /// An edit the user made was refused; `message` says why (translated).
    void editRefused(const QString &message);

private:
    void onDocumentChanged(const ChangeEvent &event);
    void rebuild();
    void recountVertices();
    static std::vector<JointId> decode(const QMimeData *data);

    EditorState *m_state;
    Document *m_document;
    /// Children of each joint (key 0: the roots), and each joint's row among its siblings.
    QHash<quint32, std::vector<JointId>> m_children;
    QHash<quint32, int> m_row;
    QHash<quint32, int> m_vertexCounts;
    QTimer *m_recount;
    QIcon m_ballIcon, m_hingeIcon, m_fixedIcon;
};

} // namespace marionette
