#include "ms3dsamplegenerator.h"

#include "ms3dweights.h"

#include <algorithm>
#include <cmath>

namespace marionette {

Ms3dFile generateMs3dSample(const Ms3dSampleOptions &options)
{
    // 2 × rings × segments triangles must fit the u16 counts and indices.
    const int rings = std::clamp(options.rings, 3, Ms3dLimits::MaxTriangles / 6);
    const int segments = std::clamp(options.segments, 3, Ms3dLimits::MaxTriangles / 2 / rings);
    const int jointCount = std::clamp(options.joints, 0, Ms3dLimits::MaxJoints);
    const int groupCount = std::clamp(options.groups, 1, std::min(rings, Ms3dLimits::MaxGroups));
    const int materialCount = std::clamp(options.materials, 0, Ms3dLimits::MaxMaterials);
    constexpr double pi = 3.14159265358979323846;
    constexpr double majorRadius = 1.0;
    constexpr double minorRadius = 0.25;

    Ms3dFile file;
    file.keyframer = Ms3dKeyframer{24.0f, 1.0f, std::max(1, options.keysPerJoint)};

    // Joints: a chain spread evenly around the main circle (angle a_j = 2πj/J).
    file.joints.resize(jointCount);
    for (int j = 0; j < jointCount; ++j) {
        Ms3dJoint &joint = file.joints[j];
        joint.flags = quint8(j % 3 == 0 ? 8 : 0);
        joint.name = "joint" + QByteArray::number(j);
        if (j > 0)
            joint.parentName = "joint" + QByteArray::number(j - 1);
        const double a = 2 * pi * j / jointCount;
        const double prev = 2 * pi * (j - 1) / jointCount;
        // Root: absolute position; children: offset from the previous joint (no rest rotation
        // on most joints, one on every fourth, as real rigs mix both).
        const double x = majorRadius * std::cos(a), z = majorRadius * std::sin(a);
        const double px = j > 0 ? majorRadius * std::cos(prev) : 0;
        const double pz = j > 0 ? majorRadius * std::sin(prev) : 0;
        joint.position[0] = float(x - px);
        joint.position[1] = 0;
        joint.position[2] = float(z - pz);
        if (j % 4 == 1)
            joint.rotation[1] = float(0.1 * j);
        const int keys = std::max(0, options.keysPerJoint);
        joint.rotationKeys.resize(keys);
        for (int k = 0; k < keys; ++k) {
            Ms3dKey &key = joint.rotationKeys[k];
            key.time = float(k + 1) / file.keyframer.fps; // 1-based frames
            key.v[0] = float(0.3 * std::sin(0.2 * k + j));
            key.v[2] = float(0.2 * std::cos(0.3 * k + j));
        }
        joint.translationKeys.resize(keys / 2);
        for (int k = 0; k < keys / 2; ++k) {
            Ms3dKey &key = joint.translationKeys[k];
            key.time = float(2 * k + 1) / file.keyframer.fps;
            key.v[1] = float(0.01 * std::sin(0.5 * k));
        }
    }

    // Vertices: ring r at main angle u, segment s at tube angle v.
    file.vertices.resize(qsizetype(rings) * segments);
    if (jointCount > 0)
        file.vertexExtra.records.resize(file.vertices.size());
    for (int r = 0; r < rings; ++r) {
        const double u = 2 * pi * r / rings;
        for (int s = 0; s < segments; ++s) {
            const double v = 2 * pi * s / segments;
            Ms3dVertex &vertex = file.vertices[qsizetype(r) * segments + s];
            const double radius = majorRadius + minorRadius * std::cos(v);
            vertex.position[0] = float(radius * std::cos(u));
            vertex.position[1] = float(minorRadius * std::sin(v));
            vertex.position[2] = float(radius * std::sin(u));
            vertex.flags = quint8(r == 0 && s < segments / 4 ? 2 : 0); // a few hidden
            if (jointCount == 0)
                continue;
            // Influences: the joints nearest along the circle, with a falloff that gives 1 to
            // 4 influences depending on where the ring sits between two joints and on s.
            const double position = double(r) / rings * jointCount;
            const double spread = 0.15 + 0.35 * (s % 4) / 3.0;
            Ms3dInfluence candidates[5];
            int n = 0;
            for (int d = -2; d <= 2; ++d) {
                const int j =
                    ((int(std::floor(position)) + d) % jointCount + jointCount) % jointCount;
                double distance = std::abs(position - (std::floor(position) + d));
                const double w = std::exp(-(distance * distance) / (spread * spread));
                if (w > 0.02)
                    candidates[n++] = Ms3dInfluence{j, float(w)};
            }
            const Ms3dEncodedWeights encoded = encodeMs3dInfluences(candidates, n);
            vertex.boneId = encoded.boneId;
            Ms3dVertexExtraRecord &record = file.vertexExtra.records[qsizetype(r) * segments + s];
            std::copy(encoded.boneIds, encoded.boneIds + 3, record.boneIds);
            std::copy(encoded.weights, encoded.weights + 3, record.weights);
        }
    }

    // Triangles: two per quad, per-corner normals and UVs; group by ring range.
    file.triangles.resize(2 * qsizetype(rings) * segments);
    file.groups.resize(groupCount);
    for (int g = 0; g < groupCount; ++g) {
        Ms3dGroup &group = file.groups[g];
        group.name = "group" + QByteArray::number(g);
        group.materialIndex = qint8(materialCount > 0 ? g % materialCount : -1);
        group.triangleIndices.reserve(2 * qsizetype(rings) * segments / groupCount + 2 * segments);
    }
    qsizetype t = 0;
    for (int r = 0; r < rings; ++r) {
        const int g = int(qint64(r) * groupCount / rings);
        for (int s = 0; s < segments; ++s) {
            const int r1 = (r + 1) % rings, s1 = (s + 1) % segments;
            const quint16 a = quint16(r * segments + s), b = quint16(r1 * segments + s),
                          c = quint16(r1 * segments + s1), d = quint16(r * segments + s1);
            const quint16 corners[2][3] = {{a, b, c}, {a, c, d}};
            const int ringOf[2][3] = {{r, r + 1, r + 1}, {r, r + 1, r}};
            const int segOf[2][3] = {{s, s, s + 1}, {s, s + 1, s + 1}};
            for (int half = 0; half < 2; ++half, ++t) {
                Ms3dTriangle &tri = file.triangles[t];
                tri.flags = quint16(r == 1 && s < 2 ? 2 : 0);
                tri.smoothingGroup = 1;
                tri.groupIndex = quint8(g);
                for (int k = 0; k < 3; ++k) {
                    tri.vertexIndices[k] = corners[half][k];
                    const double u = 2 * pi * ringOf[half][k] / rings;
                    const double v = 2 * pi * segOf[half][k] / segments;
                    tri.normals[k][0] = float(std::cos(v) * std::cos(u));
                    tri.normals[k][1] = float(std::sin(v));
                    tri.normals[k][2] = float(std::cos(v) * std::sin(u));
                    tri.s[k] = float(ringOf[half][k]) / float(rings);
                    tri.t[k] = float(segOf[half][k]) / float(segments);
                }
                file.groups[g].triangleIndices.append(quint16(t));
            }
        }
    }

    file.materials.resize(materialCount);
    for (int m = 0; m < materialCount; ++m) {
        Ms3dMaterial &material = file.materials[m];
        material.name = "material" + QByteArray::number(m);
        material.diffuse[0] = 0.5f + 0.1f * float(m);
        material.shininess = 16;
        material.transparency = m == 1 ? 0.95f : 1.0f;
        material.mode = m == 1 ? 0x60 : 0;
        material.texture = "textures\\skin" + QByteArray::number(m) + ".png";
    }

    if (options.comments) {
        file.comments.present = true;
        for (int g = 0; g < groupCount; g += 2)
            file.comments.groupComments.append(
                Ms3dComment{g, "comment on group " + QByteArray::number(g)});
        if (materialCount > 0)
            file.comments.materialComments.append(Ms3dComment{0, "material comment"});
        if (jointCount > 0)
            file.comments.jointComments.append(Ms3dComment{0, "root joint comment"});
        file.comments.hasModelComment = true;
        file.comments.modelComment = "generated by generateMs3dSample\r\nsecond line";
    }
    if (jointCount > 0) {
        file.comments.present = true;
        file.vertexExtra.present = true;
        file.vertexExtra.subVersion = 2;
        file.jointExtra.present = true;
        for (int j = 0; j < jointCount; ++j)
            file.jointExtra.colors.append({float(j) / jointCount, 1.0f, 0.25f});
        file.modelExtra.present = true;
        file.modelExtra.jointSize = 0.05f;
        file.modelExtra.transparencyMode = 1;
        file.modelExtra.alphaRef = 0.5f;
    }

    // referenceCount as MilkShape writes it (the writer recomputes it anyway).
    for (const Ms3dTriangle &tri : file.triangles)
        for (quint16 index : tri.vertexIndices)
            if (file.vertices[index].referenceCount < 255)
                ++file.vertices[index].referenceCount;
    return file;
}

} // namespace marionette
