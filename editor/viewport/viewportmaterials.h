#pragma once

#include <QColor>

namespace Qt3DCore {
class QNode;
}
namespace Qt3DRender {
class QMaterial;
class QParameter;
class QAbstractTexture;
} // namespace Qt3DRender

namespace marionette {

/// The viewport's own GLSL materials (OpenGL 3.3 core, the profile Qt3DWindow asks for). Qt3D's
/// stock materials have no per-vertex colour, no X-ray pass and no clip-space background, and a
/// headlight in eye space lights the orthographic views as well as the perspective one.
/// Each factory returns a material parented to `parent`; colours and opacity are QParameters on
/// the material ("baseColor", "alpha", "opacity", "fadeRadius").
namespace viewportmaterials {

/// How a lit surface is drawn.
enum class LitStyle {
    /// Opaque, both faces, pushed back in depth so a wireframe on top shows.
    Solid,
    /// Solid with back faces culled: closed surfaces wound counter-clockwise seen from outside.
    SolidOutward,
    /// Solid with front faces culled: closed surfaces wound inside out (lit as Solid lights
    /// them, from the side that shows).
    SolidInward,
    /// Translucent nearest surface only: a depth-only pass, then a blended colour pass.
    XRay,
    /// Opaque, back faces culled (skeleton, gizmos).
    Opaque,
    /// Depth only, no colour, pushed back like Solid: hides what is behind the surface
    /// (the hidden lines of the wireframe).
    DepthOnly,
};

/// Lit surface: vertexPosition, vertexNormal, vertexColor (RGBA8) × uniform baseColor.
Qt3DRender::QMaterial *createLit(LitStyle style, const QColor &baseColor, float alpha,
                                 Qt3DCore::QNode *parent);

/// How unlit lines/triangles are drawn.
enum class FlatStyle {
    /// Depth tested (LessOrEqual) against what is drawn before; blended (wireframe).
    DepthTested,
    /// Drawn over whatever is there, no depth write (grid, axes, HUD).
    Overlay,
    /// Clip-space positions (the background gradient): no camera, no depth.
    ClipSpace,
};

/// Unlit: vertexPosition, vertexColor (RGBA8) × baseColor ("useVertexColor" 0 ignores the
/// colours); optional fade with the distance from the model origin ("fadeRadius" > 0).
Qt3DRender::QMaterial *createFlat(FlatStyle style, const QColor &baseColor,
                                  Qt3DCore::QNode *parent);

/// Unlit marks on the mesh surface (vertex dots, selected faces): vertex colours × baseColor,
/// blended, depth tested with a small bias towards the camera so a mark lying on the surface
/// wins against it (points and triangles alike; polygon offset does not apply to points).
/// Points are `pointSize` pixels.
Qt3DRender::QMaterial *createMarker(const QColor &baseColor, float pointSize,
                                    Qt3DCore::QNode *parent);

/// Lines in two passes: where they are in front of the depth drawn before in `front`, behind
/// it in `hidden` (the wireframe with hidden lines dimmed). Vertex colours are ignored.
Qt3DRender::QMaterial *createHiddenLineWire(const QColor &front, const QColor &hidden,
                                            Qt3DCore::QNode *parent);

/// Unlit textured quad (vertexPosition, vertexTexCoord) with uniform "opacity", drawn over what
/// is there without depth (reference sketches, HUD text).
Qt3DRender::QMaterial *createTextured(Qt3DRender::QAbstractTexture *texture, float opacity,
                                      Qt3DCore::QNode *parent);

/// Lit surface with a material's diffuse colour and optional texture (vertexTexCoord, wrapped
/// as the texture says), blended by the colour's, the texture's and `alpha`'s opacity; texels
/// almost fully transparent are discarded. Without `useTexture`, `texture` (which must be
/// there: a sampler needs one) is ignored and the colour alone shows.
Qt3DRender::QMaterial *createTexturedLit(Qt3DRender::QAbstractTexture *texture, bool useTexture,
                                         const QColor &baseColor, float alpha,
                                         Qt3DCore::QNode *parent);

/// The named parameter of a material created above, or nullptr.
Qt3DRender::QParameter *parameter(Qt3DRender::QMaterial *material, const char *name);

} // namespace viewportmaterials
} // namespace marionette
