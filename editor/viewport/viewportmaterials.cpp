#include "viewportmaterials.h"

#include <Qt3DRender/QAbstractTexture>
#include <Qt3DRender/QBlendEquation>
#include <Qt3DRender/QBlendEquationArguments>
#include <Qt3DRender/QColorMask>
#include <Qt3DRender/QCullFace>
#include <Qt3DRender/QDepthTest>
#include <Qt3DRender/QEffect>
#include <Qt3DRender/QGraphicsApiFilter>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QNoDepthMask>
#include <Qt3DRender/QParameter>
#include <Qt3DRender/QPointSize>
#include <Qt3DRender/QPolygonOffset>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QShaderProgram>
#include <Qt3DRender/QTechnique>

#include <QVector3D>

#include <initializer_list>
#include <vector>

namespace marionette::viewportmaterials {

namespace {

using namespace Qt3DRender;

// Lighting in eye space: a key light from the upper right of the viewer, a dimmer fill from the
// left, a sky/ground hemisphere from the world normal, a soft rim for the silhouette. The same
// look in every view, orthographic or not, and no light entities to keep in sync with cameras.
const char *kLitVertex = R"(#version 330 core
in vec3 vertexPosition;
in vec3 vertexNormal;
in vec4 vertexColor;
uniform mat4 modelViewProjection;
uniform mat3 modelViewNormal;
out vec3 eyeNormal;
out vec4 color;
void main()
{
    eyeNormal = modelViewNormal * vertexNormal;
    color = vertexColor;
    gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
}
)";

const char *kLitFragment = R"(#version 330 core
in vec3 eyeNormal;
in vec4 color;
uniform vec4 baseColor;
uniform float alpha;
uniform mat4 viewMatrix;
out vec4 fragColor;
void main()
{
    vec3 n = normalize(eyeNormal);
    if (!gl_FrontFacing)
        n = -n;
    // The world's up in eye space (the camera's view matrix is a rotation and a shift).
    float up = dot(n, normalize(mat3(viewMatrix)[1]));
    const vec3 key = normalize(vec3(0.45, 0.65, 0.62));
    const vec3 fill = normalize(vec3(-0.7, 0.1, 0.45));
    const vec3 viewer = vec3(0.0, 0.0, 1.0);
    vec3 albedo = baseColor.rgb * color.rgb;
    float diffuse = 0.78 * max(dot(n, key), 0.0) + 0.28 * max(dot(n, fill), 0.0);
    vec3 sky = vec3(0.46, 0.48, 0.52);
    vec3 ground = vec3(0.20, 0.19, 0.18);
    vec3 ambient = mix(ground, sky, 0.5 + 0.5 * up);
    float specular = 0.18 * pow(max(dot(n, normalize(key + viewer)), 0.0), 40.0);
    float rim = 0.16 * pow(1.0 - max(dot(n, viewer), 0.0), 3.0);
    vec3 lit = albedo * (ambient + diffuse) + vec3(specular + rim);
    fragColor = vec4(lit, alpha * baseColor.a * color.a);
}
)";

const char *kFlatVertex = R"(#version 330 core
in vec3 vertexPosition;
in vec4 vertexColor;
uniform mat4 modelViewProjection;
uniform mat4 modelMatrix;
uniform float clipSpace;
out vec4 color;
out vec3 worldPosition;
void main()
{
    color = vertexColor;
    worldPosition = (modelMatrix * vec4(vertexPosition, 1.0)).xyz;
    if (clipSpace > 0.5)
        gl_Position = vec4(vertexPosition.xy, 0.0, 1.0);
    else
        gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
}
)";

const char *kMarkerVertex = R"(#version 330 core
in vec3 vertexPosition;
in vec4 vertexColor;
uniform mat4 modelViewProjection;
uniform float pointSize;
uniform float depthBias;
out vec4 color;
void main()
{
    color = vertexColor;
    gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
    gl_Position.z -= depthBias * gl_Position.w;
    gl_PointSize = pointSize;
}
)";

const char *kMarkerFragment = R"(#version 330 core
in vec4 color;
uniform vec4 baseColor;
out vec4 fragColor;
void main()
{
    fragColor = baseColor * color;
}
)";

const char *kFlatFragment = R"(#version 330 core
in vec4 color;
in vec3 worldPosition;
uniform vec4 baseColor;
uniform float fadeRadius;
uniform float useVertexColor;
out vec4 fragColor;
void main()
{
    vec4 c = baseColor * mix(vec4(1.0), color, useVertexColor);
    if (fadeRadius > 0.0)
        c.a *= clamp(1.6 - length(worldPosition) / fadeRadius, 0.0, 1.0);
    fragColor = c;
}
)";

const char *kTexturedVertex = R"(#version 330 core
in vec3 vertexPosition;
in vec2 vertexTexCoord;
uniform mat4 modelViewProjection;
out vec2 texCoord;
void main()
{
    texCoord = vertexTexCoord;
    gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
}
)";

const char *kTexturedFragment = R"(#version 330 core
in vec2 texCoord;
uniform sampler2D image;
uniform float opacity;
out vec4 fragColor;
void main()
{
    vec4 c = texture(image, texCoord);
    fragColor = vec4(c.rgb, c.a * opacity);
}
)";

// The lit shading with the material's diffuse colour and texture (MS3D per-corner UVs, t from
// the top of the image as the painted texture stores it), for the textured mode.
const char *kTexturedLitVertex = R"(#version 330 core
in vec3 vertexPosition;
in vec3 vertexNormal;
in vec4 vertexColor;
in vec2 vertexTexCoord;
uniform mat4 modelViewProjection;
uniform mat3 modelViewNormal;
out vec3 eyeNormal;
out vec4 color;
out vec2 texCoord;
void main()
{
    eyeNormal = modelViewNormal * vertexNormal;
    color = vertexColor;
    texCoord = vertexTexCoord;
    gl_Position = modelViewProjection * vec4(vertexPosition, 1.0);
}
)";

const char *kTexturedLitFragment = R"(#version 330 core
in vec3 eyeNormal;
in vec4 color;
in vec2 texCoord;
uniform vec4 baseColor;
uniform float alpha;
uniform float useTexture;
uniform sampler2D image;
uniform mat4 viewMatrix;
out vec4 fragColor;
void main()
{
    vec4 texel = vec4(1.0);
    if (useTexture > 0.5) {
        texel = texture(image, texCoord);
        // The painted texture holds premultiplied colour.
        if (texel.a > 0.0)
            texel.rgb /= texel.a;
    }
    float a = alpha * baseColor.a * color.a * texel.a;
    if (a < 0.04)
        discard;
    vec3 n = normalize(eyeNormal);
    if (!gl_FrontFacing)
        n = -n;
    // The world's up in eye space (the camera's view matrix is a rotation and a shift).
    float up = dot(n, normalize(mat3(viewMatrix)[1]));
    const vec3 key = normalize(vec3(0.45, 0.65, 0.62));
    const vec3 fill = normalize(vec3(-0.7, 0.1, 0.45));
    const vec3 viewer = vec3(0.0, 0.0, 1.0);
    vec3 albedo = baseColor.rgb * color.rgb * texel.rgb;
    float diffuse = 0.72 * max(dot(n, key), 0.0) + 0.25 * max(dot(n, fill), 0.0);
    vec3 ambient = mix(vec3(0.30, 0.29, 0.28), vec3(0.55, 0.56, 0.58), 0.5 + 0.5 * up);
    float specular = 0.10 * pow(max(dot(n, normalize(key + viewer)), 0.0), 40.0);
    fragColor = vec4(albedo * (ambient + diffuse) + vec3(specular), a);
}
)";

QVector4D toVector(const QColor &c)
{
    return {float(c.redF()), float(c.greenF()), float(c.blueF()), float(c.alphaF())};
}

QShaderProgram *program(const char *vertex, const char *fragment)
{
    auto *shader = new QShaderProgram;
    shader->setVertexShaderCode(vertex);
    shader->setFragmentShaderCode(fragment);
    return shader;
}

QRenderState *depthTest(QDepthTest::DepthFunction function)
{
    auto *state = new QDepthTest;
    state->setDepthFunction(function);
    return state;
}

QRenderState *cull(QCullFace::CullingMode mode)
{
    auto *state = new QCullFace;
    state->setMode(mode);
    return state;
}

std::vector<QRenderState *> alphaBlend()
{
    auto *equation = new QBlendEquation;
    equation->setBlendFunction(QBlendEquation::Add);
    auto *arguments = new QBlendEquationArguments;
    arguments->setSourceRgb(QBlendEquationArguments::SourceAlpha);
    arguments->setDestinationRgb(QBlendEquationArguments::OneMinusSourceAlpha);
    arguments->setSourceAlpha(QBlendEquationArguments::One);
    arguments->setDestinationAlpha(QBlendEquationArguments::OneMinusSourceAlpha);
    return {equation, arguments};
}

QRenderPass *pass(const char *vertex, const char *fragment, std::vector<QRenderState *> states)
{
    auto *renderPass = new QRenderPass;
    renderPass->setShaderProgram(program(vertex, fragment));
    for (QRenderState *state : states)
        renderPass->addRenderState(state);
    return renderPass;
}

QMaterial *material(std::initializer_list<QRenderPass *> passes,
                    std::initializer_list<QParameter *> parameters, Qt3DCore::QNode *parent)
{
    auto *technique = new QTechnique;
    technique->graphicsApiFilter()->setApi(QGraphicsApiFilter::OpenGL);
    technique->graphicsApiFilter()->setProfile(QGraphicsApiFilter::CoreProfile);
    technique->graphicsApiFilter()->setMajorVersion(3);
    technique->graphicsApiFilter()->setMinorVersion(3);
    for (QRenderPass *renderPass : passes)
        technique->addRenderPass(renderPass);
    auto *effect = new QEffect;
    effect->addTechnique(technique);
    auto *result = new QMaterial(parent);
    result->setEffect(effect);
    for (QParameter *p : parameters)
        result->addParameter(p);
    return result;
}

} // namespace

QMaterial *createLit(LitStyle style, const QColor &baseColor, float alpha, Qt3DCore::QNode *parent)
{
    auto *colour = new QParameter(QStringLiteral("baseColor"), toVector(baseColor));
    auto *opacity = new QParameter(QStringLiteral("alpha"), alpha);
    switch (style) {
    case LitStyle::Solid:
    case LitStyle::SolidOutward:
    case LitStyle::SolidInward: {
        auto *offset = new QPolygonOffset;
        offset->setScaleFactor(1.0f);
        offset->setDepthSteps(1.0f);
        const QCullFace::CullingMode culling = style == LitStyle::SolidOutward ? QCullFace::Back
                                               : style == LitStyle::SolidInward
                                                   ? QCullFace::Front
                                                   : QCullFace::NoCulling;
        return material(
            {pass(kLitVertex, kLitFragment, {depthTest(QDepthTest::Less), cull(culling), offset})},
            {colour, opacity}, parent);
    }
    case LitStyle::XRay: {
        auto *noColour = new QColorMask;
        noColour->setRedMasked(false);
        noColour->setGreenMasked(false);
        noColour->setBlueMasked(false);
        noColour->setAlphaMasked(false);
        std::vector<QRenderState *> blended = alphaBlend();
        blended.push_back(depthTest(QDepthTest::LessOrEqual));
        blended.push_back(new QNoDepthMask);
        blended.push_back(cull(QCullFace::NoCulling));
        return material({pass(kLitVertex, kLitFragment,
                              {depthTest(QDepthTest::Less), cull(QCullFace::NoCulling), noColour}),
                         pass(kLitVertex, kLitFragment, blended)},
                        {colour, opacity}, parent);
    }
    case LitStyle::DepthOnly: {
        auto *offset = new QPolygonOffset;
        offset->setScaleFactor(1.0f);
        offset->setDepthSteps(1.0f);
        auto *noColour = new QColorMask;
        noColour->setRedMasked(false);
        noColour->setGreenMasked(false);
        noColour->setBlueMasked(false);
        noColour->setAlphaMasked(false);
        return material(
            {pass(kLitVertex, kLitFragment,
                  {depthTest(QDepthTest::Less), cull(QCullFace::NoCulling), offset, noColour})},
            {colour, opacity}, parent);
    }
    case LitStyle::Opaque:
        break;
    }
    return material(
        {pass(kLitVertex, kLitFragment, {depthTest(QDepthTest::Less), cull(QCullFace::Back)})},
        {colour, opacity}, parent);
}

QMaterial *createFlat(FlatStyle style, const QColor &baseColor, Qt3DCore::QNode *parent)
{
    auto *colour = new QParameter(QStringLiteral("baseColor"), toVector(baseColor));
    auto *fade = new QParameter(QStringLiteral("fadeRadius"), 0.0f);
    auto *clip =
        new QParameter(QStringLiteral("clipSpace"), style == FlatStyle::ClipSpace ? 1.0f : 0.0f);
    std::vector<QRenderState *> states = alphaBlend();
    states.push_back(cull(QCullFace::NoCulling));
    if (style == FlatStyle::DepthTested) {
        states.push_back(depthTest(QDepthTest::LessOrEqual));
    } else {
        states.push_back(depthTest(QDepthTest::Always));
        states.push_back(new QNoDepthMask);
    }
    auto *useColors = new QParameter(QStringLiteral("useVertexColor"), 1.0f);
    return material({pass(kFlatVertex, kFlatFragment, states)}, {colour, fade, clip, useColors},
                    parent);
}

QMaterial *createMarker(const QColor &baseColor, float pointSize, Qt3DCore::QNode *parent)
{
    // An opaque colour draws without blending: a software renderer then writes the marks
    // without reading the frame back (all 65k selected vertices of a big rig cost 15 ms a
    // frame blended).
    std::vector<QRenderState *> states =
        baseColor.alpha() == 255 ? std::vector<QRenderState *>{} : alphaBlend();
    states.push_back(cull(QCullFace::NoCulling));
    states.push_back(depthTest(QDepthTest::LessOrEqual));
    states.push_back(new QNoDepthMask);
    auto *size = new QPointSize;
    size->setSizeMode(QPointSize::Programmable); // gl_PointSize from the shader
    states.push_back(size);
    return material({pass(kMarkerVertex, kMarkerFragment, states)},
                    {new QParameter(QStringLiteral("baseColor"), toVector(baseColor)),
                     new QParameter(QStringLiteral("pointSize"), pointSize),
                     // About 1/1000 of the depth range: enough to beat the surface the mark is
                     // on, too little to show marks through a limb in front.
                     new QParameter(QStringLiteral("depthBias"), 0.0008f)},
                    parent);
}

QMaterial *createHiddenLineWire(const QColor &front, const QColor &hidden, Qt3DCore::QNode *parent)
{
    auto linePass = [](const QColor &color, QDepthTest::DepthFunction function) {
        std::vector<QRenderState *> states = alphaBlend();
        states.push_back(depthTest(function));
        states.push_back(new QNoDepthMask);
        QRenderPass *p = pass(kFlatVertex, kFlatFragment, states);
        // Per pass, so the two passes draw in their own colours.
        p->addParameter(new QParameter(QStringLiteral("baseColor"), toVector(color)));
        return p;
    };
    return material(
        {linePass(front, QDepthTest::LessOrEqual), linePass(hidden, QDepthTest::Greater)},
        {new QParameter(QStringLiteral("fadeRadius"), 0.0f),
         new QParameter(QStringLiteral("clipSpace"), 0.0f),
         new QParameter(QStringLiteral("useVertexColor"), 0.0f)},
        parent);
}

QMaterial *createTextured(QAbstractTexture *texture, float opacity, Qt3DCore::QNode *parent)
{
    std::vector<QRenderState *> states = alphaBlend();
    states.push_back(cull(QCullFace::NoCulling));
    states.push_back(depthTest(QDepthTest::Always));
    states.push_back(new QNoDepthMask);
    return material({pass(kTexturedVertex, kTexturedFragment, states)},
                    {new QParameter(QStringLiteral("image"), texture),
                     new QParameter(QStringLiteral("opacity"), opacity)},
                    parent);
}

QMaterial *createTexturedLit(QAbstractTexture *texture, bool useTexture, const QColor &baseColor,
                             float alpha, Qt3DCore::QNode *parent)
{
    // Blended for alpha maps and hair; depth still written so the nearest surface wins (the
    // fully transparent texels are discarded, so they hide nothing).
    std::vector<QRenderState *> states = alphaBlend();
    states.push_back(cull(QCullFace::NoCulling));
    states.push_back(depthTest(QDepthTest::Less));
    auto *offset = new QPolygonOffset;
    offset->setScaleFactor(1.0f);
    offset->setDepthSteps(1.0f);
    states.push_back(offset);
    return material({pass(kTexturedLitVertex, kTexturedLitFragment, states)},
                    {new QParameter(QStringLiteral("baseColor"), toVector(baseColor)),
                     new QParameter(QStringLiteral("alpha"), alpha),
                     new QParameter(QStringLiteral("useTexture"), useTexture ? 1.0f : 0.0f),
                     new QParameter(QStringLiteral("image"), texture)},
                    parent);
}

QParameter *parameter(QMaterial *material, const char *name)
{
    if (!material)
        return nullptr;
    const QString key = QString::fromLatin1(name);
    for (QParameter *p : material->parameters()) {
        if (p->name() == key)
            return p;
    }
    return nullptr;
}

} // namespace marionette::viewportmaterials
