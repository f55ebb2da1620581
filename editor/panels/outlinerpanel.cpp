#include "outlinerpanel.h"

#include "outlinermodel.h"

#include "editor/application/editorstate.h"
#include "model/document.h"

#include <QAction>
#include <QEvent>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QMenu>
#include <QTreeView>
#include <QVBoxLayout>

namespace marionette {

OutlinerPanel::OutlinerPanel(EditorState *state, QWidget *parent)
    : QWidget(parent), m_state(state), m_model(new OutlinerModel(state, this)),
      m_view(new QTreeView(this)), m_selectChildren(new QAction(this))
{
    setObjectName(QStringLiteral("outlinerPanel"));
    m_view->setObjectName(QStringLiteral("outlinerView"));
    m_view->setModel(m_model);
    m_view->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setDragDropMode(QAbstractItemView::InternalMove);
    m_view->setDefaultDropAction(Qt::MoveAction);
    m_view->setDragEnabled(true);
    m_view->setAcceptDrops(true);
    m_view->setDropIndicatorShown(true);
    m_view->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_view->setUniformRowHeights(true);
    m_view->setContextMenuPolicy(Qt::CustomContextMenu);
    // Deep skeletons with long H-Anim names: names take the room there is, both columns elide
    // in the middle (the ends of "l_metatarsophalangeal_2" tell joints apart).
    m_view->setIndentation(12);
    m_view->setTextElideMode(Qt::ElideMiddle);
    m_view->header()->setStretchLastSection(false);
    m_view->header()->setSectionResizeMode(OutlinerModel::NameColumn, QHeaderView::Stretch);
    m_view->header()->setSectionResizeMode(OutlinerModel::HanimNameColumn,
                                           QHeaderView::Interactive);
    m_view->header()->resizeSection(OutlinerModel::HanimNameColumn, 100);
    for (int column : {int(OutlinerModel::VerticesColumn), int(OutlinerModel::LockColumn)})
        m_view->header()->setSectionResizeMode(column, QHeaderView::ResizeToContents);
    m_view->expandAll();

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_view);

    connect(m_model, &OutlinerModel::editRefused, this, &OutlinerPanel::editRefused);
    connect(m_model, &QAbstractItemModel::modelReset, this, [this] {
        m_view->expandAll();
        syncFromState();
    });
    connect(m_view->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &OutlinerPanel::syncToState);
    connect(m_view->selectionModel(), &QItemSelectionModel::currentChanged, this,
            &OutlinerPanel::syncToState);
    connect(state, &EditorState::selectionChanged, this, &OutlinerPanel::syncFromState);
    connect(m_view, &QWidget::customContextMenuRequested, this, &OutlinerPanel::showContextMenu);
    connect(m_selectChildren, &QAction::triggered, this, &OutlinerPanel::selectChildren);
    retranslateUi();
    syncFromState();
}

void OutlinerPanel::retranslateUi()
{
    m_selectChildren->setText(tr("Select &Children"));
    m_view->setToolTip(tr("Drag a joint onto another to reparent it; double-click to rename."));
}

void OutlinerPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        // Header texts come from the model.
        Q_EMIT m_model->headerDataChanged(Qt::Horizontal, 0, OutlinerModel::ColumnCount - 1);
    }
    QWidget::changeEvent(event);
}

void OutlinerPanel::syncFromState()
{
    if (m_syncing)
        return;
    m_syncing = true;
    QItemSelection selection;
    for (JointId id : m_state->selectedJoints()) {
        const QModelIndex first = m_model->indexOf(id, 0);
        if (first.isValid())
            selection.select(first, m_model->indexOf(id, OutlinerModel::ColumnCount - 1));
    }
    QItemSelectionModel *sm = m_view->selectionModel();
    sm->select(selection, QItemSelectionModel::ClearAndSelect);
    const QModelIndex current = m_model->indexOf(m_state->currentJoint());
    sm->setCurrentIndex(current, QItemSelectionModel::NoUpdate);
    if (current.isValid())
        m_view->scrollTo(current);
    m_syncing = false;
}

void OutlinerPanel::syncToState()
{
    if (m_syncing)
        return;
    m_syncing = true;
    std::vector<JointId> joints;
    const QModelIndexList rows = m_view->selectionModel()->selectedRows(0);
    for (const QModelIndex &index : rows) {
        const JointId id = m_model->jointAt(index);
        if (id.isValid())
            joints.push_back(id);
    }
    // The current row, when selected, is the joint the inspector shows: put it last.
    const JointId current = m_model->jointAt(m_view->selectionModel()->currentIndex());
    if (current.isValid() && std::erase(joints, current) > 0)
        joints.push_back(current);
    m_state->setSelection(std::move(joints));
    m_syncing = false;
}

void OutlinerPanel::editCurrentName()
{
    const QModelIndex index = m_model->indexOf(m_state->currentJoint(), OutlinerModel::NameColumn);
    if (!index.isValid())
        return;
    m_view->setFocus();
    m_view->setCurrentIndex(index);
    m_view->edit(index);
}

void OutlinerPanel::selectChildren()
{
    const JointId current = m_state->currentJoint();
    if (!current.isValid())
        return;
    std::vector<JointId> joints = m_state->document()->rig().subtree(current);
    // Keep the clicked joint current (last).
    std::erase(joints, current);
    joints.push_back(current);
    m_state->setSelection(std::move(joints));
}

void OutlinerPanel::showContextMenu(const QPoint &pos)
{
    const QModelIndex index = m_view->indexAt(pos);
    const JointId id = m_model->jointAt(index);
    if (id.isValid() && !m_state->isSelected(id))
        m_state->selectJoint(id);
    QMenu menu(this);
    menu.addActions(m_contextActions);
    menu.addSeparator();
    m_selectChildren->setEnabled(m_state->currentJoint().isValid());
    menu.addAction(m_selectChildren);
    menu.exec(m_view->viewport()->mapToGlobal(pos));
}

} // namespace marionette
