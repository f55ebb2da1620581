#include "gltfprojectimport.h"

#include "gltfaccessors.h"
#include "gltfmeshlayout.h"

#include "model/documentcontent.h"
#include "model/meshbuilder.h"
#include "model/meshproperties.h"

#include <QCoreApplication>
#include <QHash>

#include <bit>
#include <cstring>

namespace marionette {
namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(GltfFormat)
};

template <typename T>
bool viewArray(const tinygltf::Model &model, int view, std::size_t count, std::vector<T> *out,
               QString *problem)
{
    const unsigned char *data = nullptr;
    std::size_t size = 0;
    if (!gltfViewBytes(model, view, sizeof(T), &data, &size, problem))
        return false;
    if (count != std::size_t(-1) && size != count * sizeof(T)) {
        *problem =
            Text::tr("buffer view %1 does not have the size its project data says").arg(view);
        return false;
    }
    out->resize(size / sizeof(T));
    if (size > 0)
        std::memcpy(out->data(), data, size);
    return true;
}

struct Corner
{
    int vertex = -1;
    std::array<OpenMesh::Vec3f, 3> normals;
    std::array<OpenMesh::Vec2f, 3> uvs;
    int corners[3] = {-1, -1, -1};
};

} // namespace

bool importGltfProject(const tinygltf::Model &model, const GltfProjectData &data,
                       DocumentContent *out, QString *problem, QStringList *warnings)
{
    auto fail = [problem](const QString &why) {
        *problem = why;
        return false;
    };
    const std::size_t vertexCount = std::size_t(data.sourceVertexCount);
    const std::size_t faceCount = std::size_t(data.faceCount);
    const std::size_t gltfCount = std::size_t(data.gltfVertexCount);
    const std::vector<tinygltf::Primitive> noPrimitives;
    const std::vector<tinygltf::Primitive> &primitives =
        model.meshes.empty() ? noPrimitives : model.meshes[0].primitives;
    if (primitives.size() != data.primitiveGroups.size())
        return fail(Text::tr("its mesh has %1 primitives where the project data has %2")
                        .arg(primitives.size())
                        .arg(data.primitiveGroups.size()));
    if (vertexCount > kMaxGltfAccessorCount || faceCount > kMaxGltfAccessorCount)
        return fail(Text::tr("its project data has impossible counts"));

    std::vector<std::uint32_t> vertexSource, faceOfTriangle;
    if (!viewArray(model, data.arrays.vertexSource, gltfCount, &vertexSource, problem) ||
        !viewArray(model, data.arrays.faceOfTriangle, faceCount, &faceOfTriangle, problem))
        return false;

    // The rig, in skin order, with every field.
    const int jointCount = static_cast<int>(data.joints.size());
    if (jointCount > static_cast<int>(model.nodes.size()))
        return fail(Text::tr("its project data lists more joints than the file has nodes"));
    QHash<QString, const MarionetteJointData *> blockJoint;
    for (const MarionetteJointData &j : data.block.joints)
        blockJoint.insert(j.name, &j);
    std::vector<RigJoint> joints;
    std::vector<JointId> jointIds;
    for (int i = 0; i < jointCount; ++i) {
        const GltfProjectData::Joint &pj = data.joints[std::size_t(i)];
        RigJoint j;
        j.id = JointId{pj.id};
        j.parent = JointId{pj.parent};
        j.name = QString::fromStdString(model.nodes[std::size_t(i)].name);
        j.comment = pj.comment;
        j.color = pj.color;
        j.hasColor = pj.hasColor;
        j.ms3dFlags = pj.ms3dFlags;
        j.unresolvedParentName = pj.unresolvedParentName;
        const MarionetteJointData *b = blockJoint.value(j.name);
        if (!b)
            return fail(Text::tr("joint '%1' has no project data").arg(j.name));
        j.hanimName = b->hanimName;
        j.type = b->type;
        j.axis = b->axis;
        j.limits = b->limits;
        j.pose = b->pose;
        j.offset = b->offset;
        j.restRotation = b->restRotation;
        joints.push_back(j);
        jointIds.push_back(j.id);
    }
    jointIds.push_back(JointId{}); // the extra "unskinned" joint
    // The block's doubles bit for bit, when the file has them in the expected number.
    MarionetteBlock block = data.block;
    if (data.arrays.exactDoubles >= 0) {
        std::vector<double> d;
        const std::size_t expected = 1 + 18 * joints.size() + 4 * block.referenceImages.size();
        if (!viewArray(model, data.arrays.exactDoubles, expected, &d, problem))
            return false;
        std::size_t k = 0;
        block.unitsPerMetre = d[k++];
        for (RigJoint &j : joints) {
            for (Eigen::Vector3d *v : {&j.offset, &j.restRotation, &j.axis, &j.pose}) {
                *v = {d[k], d[k + 1], d[k + 2]};
                k += 3;
            }
            for (AxisLimit &a : j.limits.axis) {
                a = {d[k], d[k + 1]};
                k += 2;
            }
            std::string why;
            if (!j.limits.validate(&why) || !j.offset.allFinite() || !j.restRotation.allFinite() ||
                !j.pose.allFinite() || !(j.axis.norm() > 1e-12))
                return fail(Text::tr("joint '%1' has invalid project data").arg(j.name));
        }
        for (ReferenceImage &r : block.referenceImages) {
            r.centre = QPointF(d[k], d[k + 1]);
            r.width = d[k + 2];
            r.opacity = d[k + 3];
            k += 4;
        }
    }
    DocumentContent content;
    QString rigProblem;
    if (!content.rig.setJoints(joints, &rigProblem))
        return fail(Text::tr("its project skeleton: %1").arg(rigProblem));

    // Vertices and faces from the primitives.
    std::vector<OpenMesh::Vec3f> points(vertexCount);
    std::vector<char> placed(vertexCount, 0);
    std::vector<SkinInfluences> weights(vertexCount);
    std::vector<Corner> faces(faceCount);
    std::vector<int> faceGroup(faceCount, 0);
    std::size_t firstVertex = 0, triangle = 0;
    for (std::size_t p = 0; p < primitives.size(); ++p) {
        const tinygltf::Primitive &prim = primitives[p];
        auto attribute = [&prim](const char *name) {
            const auto it = prim.attributes.find(name);
            return it == prim.attributes.end() ? -1 : it->second;
        };
        std::vector<float> positions, normals, uvs, w;
        std::vector<std::uint32_t> indices, j;
        if (!readGltfFloats(model, attribute("POSITION"), 3, &positions, problem) ||
            !readGltfFloats(model, attribute("NORMAL"), 3, &normals, problem) ||
            !readGltfFloats(model, attribute("TEXCOORD_0"), 2, &uvs, problem) ||
            !readGltfUints(model, prim.indices, 1, &indices, problem))
            return false;
        const std::size_t n = positions.size() / 3;
        const bool skinned = attribute("JOINTS_0") >= 0;
        if (skinned && (!readGltfUints(model, attribute("JOINTS_0"), 4, &j, problem) ||
                        !readGltfFloats(model, attribute("WEIGHTS_0"), 4, &w, problem)))
            return false;
        if (normals.size() != 3 * n || uvs.size() != 2 * n || indices.size() % 3 != 0 ||
            (skinned && (j.size() != 4 * n || w.size() != 4 * n)) || firstVertex + n > gltfCount ||
            triangle + indices.size() / 3 > faceCount)
            return fail(Text::tr("primitive %1 does not match the project data").arg(p));
        for (std::size_t v = 0; v < n; ++v) {
            const std::uint32_t s = vertexSource[firstVertex + v];
            if (s >= vertexCount)
                return fail(Text::tr("primitive %1 does not match the project data").arg(p));
            if (!placed[s]) {
                placed[s] = 1;
                points[s] =
                    OpenMesh::Vec3f(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
                if (skinned) {
                    const std::uint16_t jj[4] = {
                        std::uint16_t(std::min<std::uint32_t>(j[4 * v], 65535)),
                        std::uint16_t(std::min<std::uint32_t>(j[4 * v + 1], 65535)),
                        std::uint16_t(std::min<std::uint32_t>(j[4 * v + 2], 65535)),
                        std::uint16_t(std::min<std::uint32_t>(j[4 * v + 3], 65535))};
                    weights[s] = decodeGltfInfluences(jj, &w[4 * v], jointIds);
                }
            }
        }
        for (std::size_t i = 0; i < indices.size(); i += 3, ++triangle) {
            const std::uint32_t f = faceOfTriangle[triangle];
            if (f >= faceCount || faces[f].vertex >= 0)
                return fail(Text::tr("primitive %1 does not match the project data").arg(p));
            Corner &face = faces[f];
            face.vertex = 0;
            for (int c = 0; c < 3; ++c) {
                const std::uint32_t local = indices[i + c];
                if (local >= n)
                    return fail(Text::tr("primitive %1 has an index out of range").arg(p));
                const std::size_t g = local;
                face.corners[c] = int(vertexSource[firstVertex + g]);
                face.normals[c] =
                    OpenMesh::Vec3f(normals[3 * g], normals[3 * g + 1], normals[3 * g + 2]);
                face.uvs[c] = OpenMesh::Vec2f(uvs[2 * g], uvs[2 * g + 1]);
            }
            faceGroup[f] = data.primitiveGroups[p];
        }
        firstVertex += n;
    }
    if (firstVertex != gltfCount || triangle != faceCount)
        return fail(Text::tr("its mesh does not match the project data"));

    if (data.arrays.looseVertices >= 0) {
        std::vector<GltfMeshLayout::LooseVertex> loose;
        if (!viewArray(model, data.arrays.looseVertices, std::size_t(-1), &loose, problem))
            return false;
        for (const GltfMeshLayout::LooseVertex &l : loose) {
            if (l.vertex >= vertexCount)
                return fail(Text::tr("its loose vertices do not match the project data"));
            points[l.vertex] = OpenMesh::Vec3f(l.position[0], l.position[1], l.position[2]);
            placed[l.vertex] = 1;
        }
    }
    if (std::find(placed.begin(), placed.end(), 0) != placed.end())
        return fail(Text::tr("some vertices of the project are not in the file"));
    if (data.arrays.normalFixes >= 0) {
        std::vector<GltfMeshLayout::NormalFix> fixes;
        if (!viewArray(model, data.arrays.normalFixes, std::size_t(-1), &fixes, problem))
            return false;
        for (const GltfMeshLayout::NormalFix &fix : fixes) {
            if (fix.corner >= 3 * faceCount)
                return fail(Text::tr("its normal data does not match the project data"));
            faces[fix.corner / 3].normals[fix.corner % 3] =
                OpenMesh::Vec3f(fix.normal[0], fix.normal[1], fix.normal[2]);
        }
    }
    if (data.arrays.weights >= 0) {
        std::vector<std::uint32_t> raw;
        if (!viewArray(model, data.arrays.weights, 8 * vertexCount, &raw, problem))
            return false;
        for (std::size_t v = 0; v < vertexCount; ++v) {
            for (int k = 0; k < 4; ++k) {
                weights[v].joints[k] = JointId{raw[8 * v + k]};
                weights[v].weights[k] = std::bit_cast<float>(raw[8 * v + 4 + k]);
            }
        }
    }
    std::vector<std::uint8_t> vflags, smoothing;
    std::vector<std::uint16_t> fflags;
    std::vector<meshprops::StoredMs3dWeights> storedWeights;
    if ((data.arrays.storedMs3dWeights >= 0 &&
         !viewArray(model, data.arrays.storedMs3dWeights, vertexCount, &storedWeights, problem)) ||
        (data.arrays.vertexFlags >= 0 &&
         !viewArray(model, data.arrays.vertexFlags, vertexCount, &vflags, problem)) ||
        (data.arrays.faceFlags >= 0 &&
         !viewArray(model, data.arrays.faceFlags, faceCount, &fflags, problem)) ||
        (data.arrays.smoothing >= 0 &&
         !viewArray(model, data.arrays.smoothing, faceCount, &smoothing, problem)))
        return false;

    Animation animation = data.animation;
    for (const GltfKeyViews &k : data.keyViews) {
        JointKeys keys;
        for (const auto &[view, channel] :
             {std::pair{k.rotation, &keys.rotation}, std::pair{k.translation, &keys.translation}}) {
            if (view < 0)
                continue;
            std::vector<float> values;
            if (!viewArray(model, view, std::size_t(-1), &values, problem))
                return false;
            if (values.size() % 4 != 0)
                return fail(Text::tr("its animation keys do not match the project data"));
            for (std::size_t i = 0; i < values.size(); i += 4)
                channel->push_back({values[i], {values[i + 1], values[i + 2], values[i + 3]}});
        }
        animation.keys.insert(JointId{k.joint}, keys);
    }
    content.groups = data.groups;
    for (std::size_t g = 0; g < content.groups.size(); ++g) {
        const int view =
            g < data.arrays.groupTriangleOrder.size() ? data.arrays.groupTriangleOrder[g] : -1;
        if (view < 0)
            continue;
        std::vector<std::uint32_t> order;
        if (!viewArray(model, view, std::size_t(-1), &order, problem))
            return false;
        content.groups[g].triangleOrder.assign(order.begin(), order.end());
    }

    // Nothing can fail from here on.
    MeshBuilder builder(static_cast<int>(vertexCount), static_cast<int>(faceCount));
    for (const OpenMesh::Vec3f &p : points)
        builder.addVertex(p);
    for (const Corner &f : faces)
        builder.addTriangle(f.corners[0], f.corners[1], f.corners[2], &f.normals, &f.uvs);
    if (builder.duplicatedTriangles() > 0 && warnings)
        warnings->append(Text::tr("%n triangle(s) share edges or corners in a way a manifold mesh "
                                  "cannot; they were kept with their own copies of the corners",
                                  nullptr, builder.duplicatedTriangles()));
    out->groups = std::move(content.groups);
    out->materials = data.materials;
    out->rig = std::move(content.rig);
    out->animation = std::move(animation);
    out->referenceImages = block.referenceImages;
    out->ms3d = data.ms3d;
    out->hanimTemplate = data.block.hanimTemplate;
    out->inHanimFrame = data.block.inHanimFrame;
    out->unitsPerMetre = block.unitsPerMetre;
    builder.finish(&out->mesh);
    Mesh &mesh = out->mesh;
    auto source = meshprops::sourceVertex(mesh);
    auto meshWeights = meshprops::weights(mesh);
    auto meshVFlags = meshprops::vertexFlags(mesh);
    for (std::size_t v = 0; v < mesh.n_vertices(); ++v) {
        const std::size_t s = v < vertexCount ? v : std::size_t(source[v]);
        meshWeights[v] = weights[s];
        meshVFlags[v] = vflags.empty() ? 0 : vflags[s];
    }
    if (!storedWeights.empty())
        std::copy(storedWeights.begin(), storedWeights.end(),
                  meshprops::storedMs3dWeights(mesh).begin());
    auto meshGroup = meshprops::faceGroup(mesh);
    auto meshFFlags = meshprops::faceFlags(mesh);
    auto meshSmoothing = meshprops::smoothingGroup(mesh);
    for (std::size_t f = 0; f < faceCount; ++f) {
        meshGroup[f] = faceGroup[f];
        meshFFlags[f] = fflags.empty() ? 0 : fflags[f];
        meshSmoothing[f] = smoothing.empty() ? 1 : smoothing[f];
    }
    return true;
}

} // namespace marionette
