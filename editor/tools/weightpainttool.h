#pragma once

#include "abstracttool.h"

#include "model/weights/weightbrushstroke.h"

#include <Eigen/Core>

#include <memory>
#include <optional>

namespace marionette {

class DocumentPreview;

/// Weight Paint: a brush that paints the current joint's weights on the mesh as drawn (posed or
/// not), with Blender's semantics (WeightBrushStroke: radius, strength, weight, spacing,
/// falloff, mode, front faces only, one coat per stroke, auto-normalise, locks, x-mirror).
/// The radius is in screen pixels and becomes a world radius where the stroke first hits the
/// mesh. A stroke previews through a DocumentPreview and ends as one undo step; Escape cancels
/// it. Ctrl inverts the brush for the stroke. F resizes: move the mouse, click to keep the new
/// radius (Escape keeps the old one). The views show the current joint's heat map while the
/// tool is active.
class WeightPaintTool : public AbstractTool
{
    Q_OBJECT

public:
    explicit WeightPaintTool(EditorState *state, QObject *parent = nullptr);
    ~WeightPaintTool() override;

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

    bool isPainting() const;
    bool isResizing() const { return m_resizing; }

Q_SIGNALS:
    /// A stroke could not start; `message` says why (no joint, a locked joint, ...).
    void refused(const QString &message);

private:
    std::optional<Eigen::Vector3d> hit(const ToolEvent &event) const;
    void paintAt(const ToolEvent &event);
    void showCursor(const ToolEvent &event);
    void cancelStroke();
    void resetCaches();

    WeightBrushStroke m_stroke;
    std::unique_ptr<DocumentPreview> m_preview;
    std::shared_ptr<const VertexNeighbours> m_neighbours;
    std::shared_ptr<const MirrorVertexMap> m_mirror;
    bool m_resizing = false;
    QPointF m_resizeCentre;
    ViewKind m_resizeView = ViewKind::Perspective;
    double m_radiusBefore = 0.0;
    WeightDisplay m_displayBefore = WeightDisplay::Off;
};

} // namespace marionette
