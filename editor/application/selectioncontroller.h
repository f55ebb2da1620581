#pragma once

#include <QObject>
#include <QString>

namespace marionette {

class Document;
class EditorState;

/// The Select menu: all, none, invert, grow, shrink, linked and "vertices of the active joint",
/// applied to what the selection mode selects (joints, vertices or faces), and the status-bar
/// summary of the selection. Selecting is not an undo step.
class SelectionController : public QObject
{
    Q_OBJECT

public:
    explicit SelectionController(EditorState *state, QObject *parent = nullptr);

    void selectAll();
    void selectNone();
    void invert();
    void grow();
    void shrink();
    void selectLinked();
    /// Selects the vertices the current joint influences with at least `threshold` (0..1) and
    /// switches to vertex mode. False when there is no current joint.
    bool selectByJoint(double threshold);

    /// "3 joints selected", "120 of 1,789 vertices selected", ... for the status bar.
    QString summary() const;

Q_SIGNALS:
    /// The summary may have changed.
    void summaryChanged(const QString &summary);

private:
    void emitSummary();

    EditorState *m_state;
};

} // namespace marionette
