#pragma once

#include <QDialog>
#include <QList>
#include <QPair>
#include <QString>

class QAction;
class QTableWidget;

namespace marionette {

/// Help ▸ Keyboard Shortcuts: every action with a shortcut, in menu order.
class ShortcutsDialog : public QDialog
{
    Q_OBJECT

public:
    /// `extraRows` are (what, keys) pairs for input that has no action (mouse, view keys).
    ShortcutsDialog(const QList<QAction *> &actions,
                    const QList<QPair<QString, QString>> &extraRows, QWidget *parent = nullptr);

    QTableWidget *table() const { return m_table; }

private:
    QTableWidget *m_table;
};

} // namespace marionette
