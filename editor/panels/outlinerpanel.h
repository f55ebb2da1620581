#pragma once

#include "model/jointid.h"

#include <QList>
#include <QWidget>

class QAction;
class QTreeView;

namespace marionette {

class EditorState;
class OutlinerModel;

/// The skeleton outliner: the joint tree with names and H-Anim names. Its selection follows
/// EditorState both ways; rename in place (F2 / double click), drag and drop to reparent, and a
/// context menu (add child, rename, delete, select children).
class OutlinerPanel : public QWidget
{
    Q_OBJECT

public:
    explicit OutlinerPanel(EditorState *state, QWidget *parent = nullptr);

    OutlinerModel *model() const { return m_model; }
    QTreeView *view() const { return m_view; }
    /// Actions of the main window shown in the context menu before "Select Children".
    void setContextActions(const QList<QAction *> &actions) { m_contextActions = actions; }
    /// Starts editing the current joint's name in place.
    void editCurrentName();
    /// Selects the current joint's whole subtree.
    void selectChildren();

Q_SIGNALS:
    /// An edit made here was refused (rename to a used name, reparent under a child, ...).
    void editRefused(const QString &message);

protected:
    void changeEvent(QEvent *event) override;

private:
    void syncFromState();
    void syncToState();
    void showContextMenu(const QPoint &pos);
    void retranslateUi();

    EditorState *m_state;
    OutlinerModel *m_model;
    QTreeView *m_view;
    QAction *m_selectChildren;
    QList<QAction *> m_contextActions;
    bool m_syncing = false;
};

} // namespace marionette
