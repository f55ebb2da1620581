#include "editor/application/meshmenu.h"

#include "editor/application/mainactions.h"
#include "editor/application/modellingcontroller.h"
#include "editor/viewport/viewportwidget.h"

#include <QAction>

namespace marionette {

namespace {

/// The view the mouse is over, as a sketch view (the front view for the perspective one).
ReferenceView sketchViewUnder(const ViewportWidget *viewport)
{
    switch (viewport->viewUnderCursor()) {
    case ViewKind::Side:
        return ReferenceView::Side;
    case ViewKind::Top:
        return ReferenceView::Top;
    case ViewKind::Front:
    case ViewKind::Perspective:
        break;
    }
    return ReferenceView::Front;
}

} // namespace

void connectMeshMenu(MainActions *a, ModellingController *mc, ViewportWidget *viewport)
{
    auto on = [mc](QAction *action, auto &&slot) {
        QObject::connect(action, &QAction::triggered, mc, std::forward<decltype(slot)>(slot));
    };
    on(a->mirrorX, [mc] { mc->mirror(Axis::X); });
    on(a->mirrorY, [mc] { mc->mirror(Axis::Y); });
    on(a->mirrorZ, [mc] { mc->mirror(Axis::Z); });
    on(a->flattenX, [mc] { mc->flatten(Axis::X); });
    on(a->flattenY, [mc] { mc->flatten(Axis::Y); });
    on(a->flattenZ, [mc] { mc->flatten(Axis::Z); });
    on(a->alignToSketch, [mc, viewport] { mc->alignToSketchPlane(sketchViewUnder(viewport)); });
    on(a->cursorToSelection, [mc] { mc->cursorToSelection(); });
    on(a->extrude,
       [mc, viewport] { mc->extrude(viewport->viewDirection(viewport->viewUnderCursor())); });
    on(a->duplicate, [mc] { mc->duplicate(); });
    on(a->deleteMesh, [mc] { mc->deleteSelection(); });
    on(a->weld, [mc] { mc->weld(); });
    on(a->snapTogether, [mc] { mc->snapTogether(); });
    on(a->unweld, [mc] { mc->unweld(); });
    on(a->reverseWinding, [mc] { mc->reverseWinding(); });
    on(a->turnEdge, [mc] { mc->turnEdge(); });
    on(a->subdivide4, [mc] { mc->subdivide(SubdivideMode::Midpoints); });
    on(a->subdivide3, [mc] { mc->subdivide(SubdivideMode::Centre); });
    on(a->smoothAll, [mc] { mc->smoothAll(); });
    for (QAction *action : std::as_const(a->smoothingGroups))
        on(action, [mc, action] { mc->setSmoothingGroup(action->data().toInt()); });
    on(a->projectFront, [mc] { mc->projectUvs(ReferenceView::Front); });
    on(a->projectSide, [mc] { mc->projectUvs(ReferenceView::Side); });
    on(a->projectTop, [mc] { mc->projectUvs(ReferenceView::Top); });
}

} // namespace marionette
