#pragma once

// Generated, exactly mirror-symmetric test subjects for the weight brush and tools: a wavy sheet
// with a centre column on x = 0 plus two separate eye shells (the right eye is the left one
// mirrored), an l_/r_ rig whose pivots mirror exactly, and weights that mirror exactly. The
// expected vertex pairs are known from the construction, independently of MirrorVertexMap.
// Header-only; tests/model and tests/bench include it.

#include "model/documentcontent.h"
#include "model/meshbuilder.h"
#include "model/meshproperties.h"
#include "model/rig.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace weighttest {

using namespace marionette;

/// A mesh and, for every vertex, the vertex at its mirror image (itself on x = 0).
struct SymmetricMesh
{
    Mesh mesh;
    std::vector<int> mirrorOf;
    int columns = 0;
    int rows = 0;
};

/// Sheet of columns × rows vertices (columns odd) over x in [-1, 1], y in [0, 2], z a bump that
/// depends on |x| only; two triangles per cell, both faces towards +z. With `eyes`, two UV
/// spheres (6 × 8) at (±0.25, 1.7, 0.15), separate shells. x values of mirrored columns are
/// exact negatives (integer offsets from the centre column times one step).
inline SymmetricMesh symmetricMesh(int columns = 41, int rows = 41, bool eyes = true)
{
    SymmetricMesh out;
    out.columns = columns;
    out.rows = rows;
    MeshBuilder builder;
    const int half = (columns - 1) / 2;
    const float step = 1.0f / float(half);
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < columns; ++c) {
            const float x = float(c - half) * step;
            const float y = 2.0f * float(r) / float(rows - 1);
            const float z = 0.05f * std::cos(3.0f * std::abs(x)) * std::sin(2.0f * y);
            builder.addVertex(OpenMesh::Vec3f(x, y, z));
            out.mirrorOf.push_back(r * columns + (columns - 1 - c));
        }
    }
    auto at = [&](int c, int r) { return r * columns + c; };
    for (int r = 0; r + 1 < rows; ++r) {
        for (int c = 0; c + 1 < columns; ++c) {
            // Split each cell along the diagonal that mirrors onto its partner's diagonal.
            if (c < half) {
                builder.addTriangle(at(c, r), at(c + 1, r), at(c + 1, r + 1));
                builder.addTriangle(at(c, r), at(c + 1, r + 1), at(c, r + 1));
            } else {
                builder.addTriangle(at(c, r), at(c + 1, r), at(c, r + 1));
                builder.addTriangle(at(c + 1, r), at(c + 1, r + 1), at(c, r + 1));
            }
        }
    }
    if (eyes) {
        const int around = 8, along = 6;
        const int left = builder.vertexCount();
        std::vector<OpenMesh::Vec3f> sphere;
        for (int j = 0; j < along; ++j) {
            const float theta = float(M_PI) * (float(j) + 0.5f) / float(along);
            for (int i = 0; i < around; ++i) {
                const float phi = 2.0f * float(M_PI) * float(i) / float(around);
                sphere.emplace_back(0.25f + 0.05f * std::sin(theta) * std::cos(phi),
                                    1.7f + 0.05f * std::cos(theta),
                                    0.15f + 0.05f * std::sin(theta) * std::sin(phi));
            }
        }
        for (const OpenMesh::Vec3f &p : sphere)
            builder.addVertex(p);
        const int right = builder.vertexCount();
        for (const OpenMesh::Vec3f &p : sphere)
            builder.addVertex(OpenMesh::Vec3f(-p[0], p[1], p[2]));
        for (int k = 0; k < int(sphere.size()); ++k) {
            out.mirrorOf.push_back(right + k);
        }
        for (int k = 0; k < int(sphere.size()); ++k)
            out.mirrorOf.push_back(left + k);
        auto ring = [&](int base, int i, int j) { return base + j * around + (i % around); };
        for (int j = 0; j + 1 < along; ++j) {
            for (int i = 0; i < around; ++i) {
                const int a = ring(left, i, j), b = ring(left, i + 1, j);
                const int c = ring(left, i + 1, j + 1), d = ring(left, i, j + 1);
                builder.addTriangle(a, b, c);
                builder.addTriangle(a, c, d);
                // The mirror image: same corners on the right eye, winding reversed.
                const int ra = ring(right, i, j), rb = ring(right, i + 1, j);
                const int rc = ring(right, i + 1, j + 1), rd = ring(right, i, j + 1);
                builder.addTriangle(ra, rc, rb);
                builder.addTriangle(ra, rd, rc);
            }
        }
    }
    out.mesh = builder.finish();
    return out;
}

/// A joint's name with its l_/r_ side swapped (the test's own rule, independent of jointmirror).
inline QString otherSide(const QString &name)
{
    if (name.startsWith(QLatin1String("l_")))
        return QLatin1String("r_") + name.mid(2);
    if (name.startsWith(QLatin1String("r_")))
        return QLatin1String("l_") + name.mid(2);
    return name;
}

/// humanoid_root, sacroiliac, vl5, skullbase on x = 0 and l_/r_ hips, knees, shoulders, elbows
/// and eyeballs whose pivots are exact mirror images; no rest rotations.
inline Rig symmetricRig()
{
    struct J
    {
        const char *name;
        const char *parent;
        double x, y, z;
    };
    static const J joints[] = {
        {"humanoid_root", nullptr, 0.0, 0.2, 0.0},   {"sacroiliac", "humanoid_root", 0.0, 0.6, 0.0},
        {"vl5", "sacroiliac", 0.0, 1.2, 0.0},        {"skullbase", "vl5", 0.0, 1.8, 0.0},
        {"l_hip", "sacroiliac", 0.4, 0.5, 0.0},      {"l_knee", "l_hip", 0.5, 0.1, 0.0},
        {"l_shoulder", "vl5", 0.4, 1.5, 0.0},        {"l_elbow", "l_shoulder", 0.8, 1.5, 0.0},
        {"l_eyeball", "skullbase", 0.25, 1.7, 0.15},
    };
    Rig rig;
    auto add = [&](const char *name, const char *parent, const Eigen::Vector3d &world) {
        RigJoint joint;
        joint.name = QString::fromLatin1(name);
        joint.hanimName = joint.name;
        Eigen::Vector3d parentWorld = Eigen::Vector3d::Zero();
        if (parent) {
            joint.parent = rig.findByName(QString::fromLatin1(parent));
            const std::vector<Eigen::Vector3d> pivots = rig.restWorldPositions();
            parentWorld = pivots[rig.indexOf(joint.parent)];
        }
        joint.offset = world - parentWorld;
        rig.addJoint(joint);
    };
    for (const J &j : joints)
        add(j.name, j.parent, Eigen::Vector3d(j.x, j.y, j.z));
    // The right side: the same joints with x negated (offsets negate exactly).
    for (const J &j : joints) {
        if (j.x == 0.0)
            continue;
        const QByteArray name = otherSide(QString::fromLatin1(j.name)).toLatin1();
        const QByteArray parent = otherSide(QString::fromLatin1(j.parent)).toLatin1();
        add(name.constData(), parent.constData(), Eigen::Vector3d(-j.x, j.y, j.z));
    }
    return rig;
}

/// Weights from the nearest pivots (1/d², up to 4) on the +x side and the centre column (centre
/// vertices use centre joints only), and on the -x side the mirror image of the partner's
/// weights by name: exactly symmetric by construction.
inline void weighSymmetric(SymmetricMesh &subject, const Rig &rig)
{
    const std::vector<Eigen::Vector3d> pivots = rig.restWorldPositions();
    auto weights = meshprops::weights(subject.mesh);
    const int n = int(subject.mirrorOf.size());
    for (int v = 0; v < n; ++v) {
        const OpenMesh::Vec3f p = subject.mesh.point(OpenMesh::VertexHandle(v));
        if (p[0] < 0.0f)
            continue;
        const bool centre = subject.mirrorOf[v] == v;
        std::vector<std::pair<double, int>> nearest;
        for (int j = 0; j < rig.jointCount(); ++j) {
            if (centre && rig.joints()[j].name != otherSide(rig.joints()[j].name))
                continue;
            const Eigen::Vector3d d = pivots[j] - Eigen::Vector3d(p[0], p[1], p[2]);
            nearest.emplace_back(d.squaredNorm(), j);
        }
        std::sort(nearest.begin(), nearest.end());
        std::vector<std::pair<JointId, float>> pairs;
        for (int k = 0; k < 4 && k < int(nearest.size()); ++k)
            pairs.emplace_back(rig.joints()[nearest[k].second].id,
                               float(1.0 / (nearest[k].first + 0.01)));
        weights[v] = SkinInfluences::fromPairs(pairs).quantisedToPercent();
    }
    for (int v = 0; v < n; ++v) {
        const OpenMesh::Vec3f p = subject.mesh.point(OpenMesh::VertexHandle(v));
        if (p[0] >= 0.0f)
            continue;
        const SkinInfluences &source = weights[subject.mirrorOf[v]];
        std::vector<std::pair<JointId, float>> pairs;
        for (int k = 0; k < source.count(); ++k)
            pairs.emplace_back(rig.findByName(otherSide(rig.joint(source.joints[k])->name)),
                               source.weights[k]);
        weights[v] = SkinInfluences::fromPairs(pairs).quantisedToPercent();
    }
}

/// Whether vertex `b`'s weights are exactly the mirror image (by name) of vertex `a`'s.
inline bool mirrorsExactly(const Rig &rig, const SkinInfluences &a, const SkinInfluences &b)
{
    if (a.count() != b.count())
        return false;
    for (const RigJoint &joint : rig.joints())
        if (a.weightOf(joint.id) != b.weightOf(rig.findByName(otherSide(joint.name))))
            return false;
    return true;
}

/// The symmetric test document: mesh with eyes, rig and symmetric weights.
inline DocumentContent symmetricContent(SymmetricMesh *subjectOut = nullptr, int columns = 41,
                                        int rows = 41)
{
    SymmetricMesh subject = symmetricMesh(columns, rows);
    DocumentContent content;
    content.rig = symmetricRig();
    weighSymmetric(subject, content.rig);
    content.mesh = subject.mesh;
    if (subjectOut)
        *subjectOut = subject;
    return content;
}

} // namespace weighttest
