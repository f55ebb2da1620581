#pragma once

namespace marionette {

class MainActions;
class ModellingController;
class ViewportWidget;

/// Wires the Mesh menu's edits (mirror, flatten, align, extrude, duplicate, delete, weld, snap,
/// unweld, reverse, turn edge, subdivide, smoothing, project UVs) to `modelling`, one undo step
/// each. Extrude along the view and Align to Sketch Plane use the view under the mouse.
void connectMeshMenu(MainActions *actions, ModellingController *modelling,
                     ViewportWidget *viewport);

} // namespace marionette
