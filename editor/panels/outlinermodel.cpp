#include "outlinermodel.h"

#include "editor/application/editorstate.h"
#include "mirroredjointedit.h"

#include "model/commands/compositecommand.h"
#include "model/commands/renamejointcommand.h"
#include "model/commands/reparentjointcommand.h"
#include "model/commands/setjointpropertiescommand.h"
#include "model/document.h"
#include "model/weights/vertexgroups.h"

#include <QGuiApplication>
#include <QMimeData>
#include <QPalette>
#include <QTimer>
#include <QUndoStack>

namespace marionette {

QString OutlinerModel::mimeType()
{
    return QStringLiteral("application/x-marionette-joints");
}

OutlinerModel::OutlinerModel(EditorState *state, QObject *parent)
    : QAbstractItemModel(parent), m_state(state), m_document(state->document()),
      m_ballIcon(QStringLiteral(":/icons/joint-ball.svg")),
      m_hingeIcon(QStringLiteral(":/icons/joint-hinge.svg")),
      m_fixedIcon(QStringLiteral(":/icons/joint-fixed.svg")), m_recount(new QTimer(this))
{
    // A brush stroke changes weights many times a second: count once it pauses.
    m_recount->setSingleShot(true);
    m_recount->setInterval(150);
    connect(m_recount, &QTimer::timeout, this, &OutlinerModel::recountVertices);
    rebuild();
    recountVertices();
    connect(m_document, &Document::changed, this, &OutlinerModel::onDocumentChanged);
    connect(state, &EditorState::lockedJointsChanged, this, [this] {
        for (const RigJoint &joint : m_document->rig().joints()) {
            const QModelIndex cell = indexOf(joint.id, LockColumn);
            Q_EMIT dataChanged(cell, cell, {Qt::CheckStateRole});
        }
    });
}

void OutlinerModel::recountVertices()
{
    const QHash<quint32, int> old = m_vertexCounts;
    m_vertexCounts.clear();
    const QHash<JointId, int> counts = jointVertexCounts(m_document->mesh());
    for (auto it = counts.begin(); it != counts.end(); ++it)
        m_vertexCounts.insert(it.key().value, it.value());
    for (const RigJoint &joint : m_document->rig().joints()) {
        if (old.value(joint.id.value, -1) != m_vertexCounts.value(joint.id.value, 0)) {
            const QModelIndex cell = indexOf(joint.id, VerticesColumn);
            if (cell.isValid())
                Q_EMIT dataChanged(cell, cell);
        }
    }
}

void OutlinerModel::rebuild()
{
    m_children.clear();
    m_row.clear();
    // Rig order is parents-first, so siblings keep the array order.
    for (const RigJoint &joint : m_document->rig().joints()) {
        auto &siblings = m_children[joint.parent.value];
        m_row.insert(joint.id.value, static_cast<int>(siblings.size()));
        siblings.push_back(joint.id);
    }
}

void OutlinerModel::onDocumentChanged(const ChangeEvent &event)
{
    if (event.touchesAny(ChangeEvent::Weights | ChangeEvent::MeshTopology | ChangeEvent::Hierarchy))
        m_recount->start();
    if (event.touches(ChangeEvent::Hierarchy)) {
        beginResetModel();
        rebuild();
        endResetModel();
        return;
    }
    // The outliner shows names only: a rename repaints its rows, nothing else does.
    if (!event.touches(ChangeEvent::JointNames))
        return;
    if (event.joints.empty()) {
        // Possibly all joints: refresh every row cheaply through a layout-neutral reset of data.
        beginResetModel();
        rebuild();
        endResetModel();
        return;
    }
    for (JointId id : event.joints) {
        const QModelIndex first = indexOf(id, NameColumn);
        if (first.isValid())
            Q_EMIT dataChanged(first, indexOf(id, HanimNameColumn));
    }
}

JointId OutlinerModel::jointAt(const QModelIndex &index) const
{
    if (!index.isValid())
        return {};
    return JointId{static_cast<std::uint32_t>(index.internalId())};
}

QModelIndex OutlinerModel::indexOf(JointId id, int column) const
{
    const auto it = m_row.constFind(id.value);
    if (!id.isValid() || it == m_row.constEnd())
        return {};
    return createIndex(*it, column, quintptr(id.value));
}

QModelIndex OutlinerModel::index(int row, int column, const QModelIndex &parent) const
{
    if (column < 0 || column >= ColumnCount || row < 0)
        return {};
    if (parent.isValid() && parent.column() != NameColumn)
        return {};
    const auto it = m_children.constFind(jointAt(parent).value);
    if (it == m_children.constEnd() || row >= static_cast<int>(it->size()))
        return {};
    return createIndex(row, column, quintptr((*it)[row].value));
}

QModelIndex OutlinerModel::parent(const QModelIndex &child) const
{
    const RigJoint *joint = m_document->rig().joint(jointAt(child));
    if (!joint || !joint->parent.isValid())
        return {};
    return indexOf(joint->parent, NameColumn);
}

int OutlinerModel::rowCount(const QModelIndex &parent) const
{
    if (parent.isValid() && parent.column() != NameColumn)
        return 0;
    const auto it = m_children.constFind(jointAt(parent).value);
    return it == m_children.constEnd() ? 0 : static_cast<int>(it->size());
}

int OutlinerModel::columnCount(const QModelIndex &) const
{
    return ColumnCount;
}

QVariant OutlinerModel::data(const QModelIndex &index, int role) const
{
    const RigJoint *joint = m_document->rig().joint(jointAt(index));
    if (!joint)
        return {};
    if (index.column() == VerticesColumn) {
        if (role == Qt::DisplayRole)
            return m_vertexCounts.value(joint->id.value, 0);
        if (role == Qt::TextAlignmentRole)
            return int(Qt::AlignRight | Qt::AlignVCenter);
        if (role == Qt::ToolTipRole)
            return tr("%n vertices influenced by %1", nullptr,
                      m_vertexCounts.value(joint->id.value, 0))
                .arg(joint->name);
        return {};
    }
    if (index.column() == LockColumn) {
        if (role == Qt::CheckStateRole)
            return m_state->isJointLocked(joint->id) ? Qt::Checked : Qt::Unchecked;
        if (role == Qt::ToolTipRole)
            return tr("Lock the weights of %1: the brush and the weight tools leave them alone")
                .arg(joint->name);
        return {};
    }
    switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole:
        return index.column() == NameColumn ? joint->name : joint->hanimName;
    case Qt::ForegroundRole:
        // An H-Anim name equal to the joint's own name is shown dimmed: nothing new to read.
        if (index.column() == HanimNameColumn && joint->hanimName == joint->name)
            return QGuiApplication::palette().brush(QPalette::Disabled, QPalette::Text);
        return {};
    case Qt::DecorationRole:
        if (index.column() != NameColumn)
            return {};
        switch (joint->type) {
        case JointType::Ball:
            return m_ballIcon;
        case JointType::Hinge:
            return m_hingeIcon;
        case JointType::Fixed:
            return m_fixedIcon;
        }
        return {};
    case Qt::ToolTipRole: {
        QString type;
        switch (joint->type) {
        case JointType::Ball:
            type = tr("ball joint");
            break;
        case JointType::Hinge:
            type = tr("hinge joint");
            break;
        case JointType::Fixed:
            type = tr("fixed joint");
            break;
        }
        if (joint->hanimName.isEmpty())
            return tr("%1 (%2)").arg(joint->name, type);
        return tr("%1 (%2, H-Anim %3)").arg(joint->name, type, joint->hanimName);
    }
    default:
        return {};
    }
}

bool OutlinerModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    const RigJoint *joint = m_document->rig().joint(jointAt(index));
    if (joint && index.column() == LockColumn && role == Qt::CheckStateRole) {
        m_state->setJointLocked(joint->id, value.toInt() == Qt::Checked);
        return true;
    }
    if (!joint || role != Qt::EditRole || index.column() > HanimNameColumn)
        return false;
    const QString text = value.toString().trimmed();
    QString error;
    bool ok = false;
    if (index.column() == NameColumn) {
        if (text == joint->name)
            return true;
        ok = MirroredJointEdit::rename(m_state, joint->id, text, &error);
    } else {
        if (text == joint->hanimName)
            return true;
        ok = MirroredJointEdit::setHanimName(m_state, joint->id, text, &error);
    }
    if (!ok && !error.isEmpty())
        Q_EMIT editRefused(error);
    return ok;
}

Qt::ItemFlags OutlinerModel::flags(const QModelIndex &index) const
{
    if (!index.isValid())
        return Qt::ItemIsDropEnabled; // dropping on the empty area makes roots
    if (index.column() == LockColumn)
        return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable;
    if (index.column() == VerticesColumn)
        return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled |
               Qt::ItemIsDropEnabled;
    return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable | Qt::ItemIsDragEnabled |
           Qt::ItemIsDropEnabled;
}

QVariant OutlinerModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal)
        return {};
    if (role == Qt::ToolTipRole && section == LockColumn)
        return tr("Locked weights");
    if (role != Qt::DisplayRole)
        return {};
    switch (section) {
    case NameColumn:
        return tr("Joint");
    case HanimNameColumn:
        return tr("H-Anim name");
    case VerticesColumn:
        return tr("Vertices");
    case LockColumn:
        return tr("Lock");
    }
    return {};
}

Qt::DropActions OutlinerModel::supportedDragActions() const
{
    return Qt::MoveAction;
}

Qt::DropActions OutlinerModel::supportedDropActions() const
{
    return Qt::MoveAction;
}

QStringList OutlinerModel::mimeTypes() const
{
    return {mimeType()};
}

QMimeData *OutlinerModel::mimeData(const QModelIndexList &indexes) const
{
    QStringList ids;
    for (const QModelIndex &index : indexes) {
        const QString id = QString::number(jointAt(index).value);
        if (index.isValid() && !ids.contains(id))
            ids << id;
    }
    auto *data = new QMimeData;
    data->setData(mimeType(), ids.join(QLatin1Char('\n')).toLatin1());
    return data;
}

std::vector<JointId> OutlinerModel::decode(const QMimeData *data)
{
    std::vector<JointId> joints;
    if (!data || !data->hasFormat(mimeType()))
        return joints;
    for (const QByteArray &line : data->data(mimeType()).split('\n')) {
        bool ok = false;
        const uint value = line.trimmed().toUInt(&ok);
        if (ok && value != 0)
            joints.push_back(JointId{value});
    }
    return joints;
}

bool OutlinerModel::canDropMimeData(const QMimeData *data, Qt::DropAction action, int, int,
                                    const QModelIndex &parent) const
{
    if (action != Qt::MoveAction)
        return false;
    const std::vector<JointId> joints = decode(data);
    if (joints.empty())
        return false;
    const JointId newParent = jointAt(parent);
    for (JointId joint : joints) {
        if (!ReparentJointCommand::validate(m_document->rig(), joint, newParent).isEmpty())
            return false;
    }
    return true;
}

bool OutlinerModel::dropMimeData(const QMimeData *data, Qt::DropAction action, int, int,
                                 const QModelIndex &parent)
{
    if (action != Qt::MoveAction)
        return false;
    const std::vector<JointId> joints = decode(data);
    return !joints.empty() && reparent(joints, jointAt(parent));
}

bool OutlinerModel::reparent(const std::vector<JointId> &joints, JointId newParent)
{
    std::vector<JointId> moving;
    for (JointId joint : joints) {
        const RigJoint *j = m_document->rig().joint(joint);
        if (j && j->parent == newParent)
            continue; // already there
        const QString error = ReparentJointCommand::validate(m_document->rig(), joint, newParent);
        if (!error.isEmpty()) {
            Q_EMIT editRefused(error);
            return false;
        }
        moving.push_back(joint);
    }
    if (moving.empty())
        return false;
    // One drop is one undo step, however many joints it moves.
    CommandBatch batch(m_document, tr("Reparent %n joints", nullptr, int(moving.size())));
    QString error;
    for (JointId joint : moving) {
        // Built after the previous one ran: an earlier move of this drop may have changed the
        // hierarchy, and the command validates against what it finds.
        if (!batch.add(std::make_unique<ReparentJointCommand>(m_document, joint, newParent),
                       &error) &&
            !error.isEmpty()) {
            Q_EMIT editRefused(error);
            return false; // the batch puts back what it applied
        }
    }
    return batch.push();
}

} // namespace marionette
