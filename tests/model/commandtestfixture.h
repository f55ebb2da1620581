#pragma once

// A small generated document for the undo-command tests: a rotated H-Anim-like rig with l_/r_
// pairs, a triangle strip with blended weights (plus one duplicated triangle, so the mesh has
// corner-copy vertices), an animation key and a reference image. Nothing from ../shared.

#include "model/document.h"
#include "model/meshbuilder.h"
#include "model/meshproperties.h"

#include <QBuffer>
#include <QByteArray>
#include <QImage>

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace marionette::testing {

inline RigJoint makeJoint(JointId parent, const char *name, const Eigen::Vector3d &offset,
                          const Eigen::Vector3d &restRotation = Eigen::Vector3d::Zero(),
                          const char *hanimName = "")
{
    RigJoint j;
    j.parent = parent;
    j.name = QString::fromLatin1(name);
    j.hanimName = QString::fromLatin1(hanimName);
    j.offset = offset;
    j.restRotation = restRotation;
    return j;
}

/// root -> sacroiliac (rotated) -> vl5 (rotated) -> skullbase; root -> l_hip -> l_knee;
/// root -> r_hip -> r_knee. The l_/r_ joints carry H-Anim names; "left_arm"/"r_arm" only names.
inline Rig makeRig()
{
    Rig rig;
    const JointId root = rig.addJoint(
        makeJoint({}, "humanoid_root", {0.0, 1.0, 0.05}, {0.0, 0.0, 0.0}, "humanoid_root"));
    const JointId sacro =
        rig.addJoint(makeJoint(root, "sacroiliac", {0.0, 0.1, 0.0}, {0.1, 0.2, 0.3}, "sacroiliac"));
    const JointId vl5 =
        rig.addJoint(makeJoint(sacro, "vl5", {0.01, 0.2, -0.02}, {-0.2, 0.05, 0.15}, "vl5"));
    rig.addJoint(
        makeJoint(vl5, "skullbase", {0.0, 0.35, 0.01}, Eigen::Vector3d::Zero(), "skullbase"));
    const JointId lHip =
        rig.addJoint(makeJoint(root, "l_hip", {0.1, -0.05, 0.0}, {0.0, 0.0, 0.05}, "l_hip"));
    rig.addJoint(makeJoint(lHip, "l_knee", {0.0, -0.45, 0.01}, Eigen::Vector3d::Zero(), "l_knee"));
    const JointId rHip =
        rig.addJoint(makeJoint(root, "r_hip", {-0.1, -0.05, 0.0}, {0.0, 0.0, -0.05}, "r_hip"));
    rig.addJoint(makeJoint(rHip, "r_knee", {0.0, -0.45, 0.01}, Eigen::Vector3d::Zero(), "r_knee"));
    rig.addJoint(makeJoint(vl5, "l_arm", {0.2, 0.25, 0.0}));
    rig.addJoint(makeJoint(vl5, "r_arm", {-0.2, 0.25, 0.0}));
    return rig;
}

/// A vertical strip of 2 x 8 vertices (12 triangles) plus a repeated triangle that OpenMesh
/// cannot share, so vertices 16..18 are corner copies of 0, 1, 3.
inline Mesh makeMesh(float xShift = 0.0f, int rows = 7)
{
    MeshBuilder builder;
    for (int r = 0; r <= rows; ++r) {
        for (int c = 0; c < 2; ++c)
            builder.addVertex(OpenMesh::Vec3f(c == 0 ? -0.2f + xShift : 0.2f + xShift,
                                              0.25f * float(r), 0.1f * float(c)));
    }
    for (int r = 0; r < rows; ++r) {
        const int a = 2 * r;
        builder.addTriangle(a, a + 1, a + 3);
        builder.addTriangle(a, a + 3, a + 2);
    }
    builder.addTriangle(0, 1, 3); // same corners and orientation again: duplicated corners
    return builder.finish();
}

/// Blended weights by height over the rig's joints, written on every source vertex and copied to
/// the duplicates (the invariant Document keeps).
inline void weightMesh(Mesh &mesh, const Rig &rig)
{
    const JointId lowLeft = rig.findByName(u"l_knee");
    const JointId hip = rig.findByName(u"l_hip");
    const JointId root = rig.findByName(u"humanoid_root");
    const JointId sacro = rig.findByName(u"sacroiliac");
    const JointId vl5 = rig.findByName(u"vl5");
    auto weights = meshprops::weights(mesh);
    const int sources = meshprops::sourceVertexCount(mesh);
    for (int v = 0; v < sources; ++v) {
        const int row = v / 2;
        std::vector<std::pair<JointId, float>> pairs;
        if (row < 2)
            pairs = {{lowLeft, 0.75f}, {hip, 0.25f}};
        else if (row < 4)
            pairs = {{hip, 0.5f}, {root, 0.3f}, {sacro, 0.2f}};
        else if (row < 6)
            pairs = {{root, 0.6f}, {sacro, 0.4f}};
        else
            pairs = {{sacro, 0.3f}, {vl5, 0.7f}};
        weights[v] = SkinInfluences::fromPairs(pairs);
    }
    const auto source = meshprops::sourceVertex(mesh);
    for (size_t v = sources; v < weights.size(); ++v)
        weights[v] = weights[source[v]];
}

inline QByteArray pngBytes(int width, int height, QRgb colour)
{
    QImage image(width, height, QImage::Format_ARGB32);
    image.fill(colour);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return bytes;
}

inline ReferenceImage makeReferenceImage(std::uint32_t id, const char *name)
{
    ReferenceImage image;
    image.id = id;
    image.name = QString::fromLatin1(name);
    image.bytes = pngBytes(4, 2, qRgb(200, 40, 40));
    image.centre = QPointF(0.0, 1.0);
    image.width = 0.8;
    return image;
}

inline DocumentContent makeContent()
{
    DocumentContent content;
    content.rig = makeRig();
    content.mesh = makeMesh();
    weightMesh(content.mesh, content.rig);
    MeshGroup group;
    group.name = QStringLiteral("body");
    group.materialIndex = 0;
    content.groups.push_back(group);
    Material material;
    material.name = QStringLiteral("skin");
    content.materials.push_back(material);
    for (int &g : meshprops::faceGroup(content.mesh))
        g = 0;
    JointKeys keys;
    keys.rotation.push_back(AnimationKey{1.0f, {0.1f, 0.2f, 0.3f}});
    keys.translation.push_back(AnimationKey{2.0f, {0.0f, 0.01f, 0.0f}});
    content.animation.keys.insert(content.rig.findByName(u"l_knee"), keys);
    content.animation.keys.insert(content.rig.findByName(u"humanoid_root"), keys);
    content.referenceImages.push_back(makeReferenceImage(1, "front.png"));
    return content;
}

/// Rest world position of joint `name` in `doc`.
inline Eigen::Vector3d worldPosition(const Document &doc, JointId id)
{
    const int index = doc.rig().indexOf(id);
    return doc.rig().restWorldMatrices().at(index).topRightCorner<3, 1>();
}

inline Eigen::Matrix4d worldMatrix(const Document &doc, JointId id)
{
    return doc.rig().restWorldMatrices().at(doc.rig().indexOf(id));
}

inline JointId idOf(const Document &doc, const char *name)
{
    return doc.rig().findByName(QString::fromLatin1(name));
}

} // namespace marionette::testing
