#pragma once

#include "abstracttool.h"

#include <Eigen/Core>
#include <OpenMesh/Core/Geometry/VectorT.hh>

#include <memory>
#include <vector>

namespace marionette {

class DocumentPreview;
class ModellingController;

/// MilkShape's Move, Rotate and Scale tools for the selected vertices or faces (a face
/// selection moves its vertices), in every view. A left drag anywhere in a view transforms the
/// whole selection about the pivot of the transform settings (EditorState::transformSettings):
/// Move follows the cursor in the view's plane (orthographic views) or in the plane facing the
/// camera through the pivot (perspective: a screen-space drag); Rotate turns about the view's
/// axis by the angle the cursor sweeps around the pivot; Scale scales by how much farther from
/// the pivot the cursor is than where it was pressed, along the view's two screen axes in the
/// orthographic views and uniformly in the perspective one. Grid snapping snaps the screen axes.
/// The drag previews through DocumentPreview::setPoints and lands as one EditMeshCommand
/// computed against the original mesh; Escape puts everything back.
class TransformTool : public AbstractTool
{
    Q_OBJECT

public:
    enum class Mode { Move, Rotate, Scale };

    TransformTool(Mode mode, EditorState *state, ModellingController *modelling,
                  QObject *parent = nullptr);
    ~TransformTool() override;

    Mode mode() const { return m_mode; }
    QString name() const override;
    QKeySequence shortcut() const override;
    QString statusText() const override;

    void activate() override;
    void deactivate() override;
    void mousePressed(const ToolEvent &event) override;
    void mouseMoved(const ToolEvent &event) override;
    void mouseReleased(const ToolEvent &event) override;
    bool keyPressed(const ToolEvent &event) override;
    bool wantsPerspectiveDrag() const override { return true; }

    bool isDragging() const;

private:
    /// The drag so far as p' = c + L (p − c) + t (c the pivot).
    void transformFor(const ToolEvent &event, Eigen::Matrix3d *linear,
                      Eigen::Vector3d *translation) const;
    void endDrag();

    Mode m_mode;
    ModellingController *m_modelling;
    std::unique_ptr<DocumentPreview> m_preview;
    ToolEvent m_press;
    std::vector<int> m_sources; // selected source vertices (what the command transforms)
    std::vector<int> m_moved;   // those and their corner copies (what the preview moves)
    std::vector<OpenMesh::Vec3f> m_original;
    std::vector<OpenMesh::Vec3f> m_scratch;
    Eigen::Vector3d m_pivot = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_pressPoint = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_right = Eigen::Vector3d::UnitX();
    Eigen::Vector3d m_up = Eigen::Vector3d::UnitY();
    std::array<bool, 3> m_snapAxes{true, true, true};
};

} // namespace marionette
