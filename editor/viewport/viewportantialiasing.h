#pragma once

#include <QString>

namespace marionette {

/// Multisampled edges in the 3D views. A preference (Preferences ▸ Smooth edges), read when a
/// view is created, so a change shows in the next window or the next start.
enum class Antialiasing {
    /// On, unless OpenGL is a software renderer (llvmpipe, softpipe, swrast), where four samples
    /// per pixel make every frame of a 65k-triangle rig about 2.5 times slower
    /// (marionette-viewport-bench: a paint-stroke frame 94 ms with them, 36 ms without).
    Automatic,
    On,
    Off,
};

/// The mode the next 3D view uses (process-wide; Automatic until set).
void setViewportAntialiasing(Antialiasing mode);
Antialiasing viewportAntialiasing();

/// Samples per pixel for a new 3D view's surface: 4 or 0, from viewportAntialiasing().
int viewportSampleCount();

/// GL_RENDERER of a throwaway OpenGL context, made once per process ("" when none can be made).
QString openGlRendererName();

/// Whether `rendererName` (a GL_RENDERER string) is a CPU rasteriser.
bool isSoftwareRenderer(const QString &rendererName);

} // namespace marionette
