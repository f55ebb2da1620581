#pragma once

#include "model/jointid.h"
#include "model/weights/autoweights.h"
#include "model/weights/weighttools.h"

#include <QObject>
#include <QString>

#include <memory>
#include <vector>

class QWidget;

namespace marionette {

class EditorState;
class MirrorVertexMap;
struct WeightEdit;

/// The Weights menu and panel's one-shot edits: assign the selected vertices to the current
/// joint (MilkShape's Assign, 100 % or a typed weight), remove them from it, select its
/// vertices, and the weight tools (Normalize All, Limit Total, Clean, Quantize, Mirror, Smooth),
/// each on the selected vertices or on every vertex, and each one undo step. Joints locked in
/// the outliner keep their weights. Refusals and results go out as messages.
class WeightsController : public QObject
{
    Q_OBJECT

public:
    explicit WeightsController(EditorState *state, QObject *parent = nullptr);
    ~WeightsController() override;

    /// Whether the tools work on the selected vertices only (else on all of them).
    bool selectedOnly() const { return m_selectedOnly; }
    void setSelectedOnly(bool on) { m_selectedOnly = on; }

    /// Assign / Remove for `joint`, the current joint when invalid.
    bool assignSelected(double weight, JointId joint = {});
    bool removeSelected(JointId joint = {});
    bool selectAssigned();
    bool normalizeAll();
    bool limitTotal(int influences);
    bool clean(double threshold);
    bool quantize();
    bool mirror(MirrorDirection direction);
    bool smooth(int passes);
    /// Automatic weights (bone heat or envelope) on a worker thread with a progress dialog that
    /// can cancel, as one undo step: on the selected vertices only when selectedOnly(), for the
    /// selected joints only when `selectedJoints`. The report (time, islands that fell back to
    /// their nearest bone) goes out as a message. `progressParent` owns the dialog.
    bool autoWeights(AutoWeightsMethod method, bool selectedJoints, QWidget *progressParent);

Q_SIGNALS:
    /// A refusal or a short result ("Smoothed 1,204 vertices") for the status bar.
    void message(const QString &text);

private:
    /// The vertices a tool works on: the selection, or every vertex.
    std::vector<int> targetVertices() const;
    bool push(const WeightEdit &edit, const QString &text, const QString &error);

    EditorState *m_state;
    bool m_selectedOnly = true;
    std::shared_ptr<const MirrorVertexMap> m_mirror;
};

} // namespace marionette
