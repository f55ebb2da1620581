#include "ms3dconversion.h"

#include "marionetteblock.h"
#include "ms3dhierarchy.h"
#include "ms3dnames.h"
#include "ms3dweights.h"
#include "ms3dwriter.h"

#include "model/documentcontent.h"
#include "model/meshbuilder.h"
#include "model/meshproperties.h"

#include <QCoreApplication>
#include <QHash>

#include <algorithm>
#include <cstring>

namespace marionette {
namespace {

// MS3D text is Windows-ANSI; Latin-1 keeps every byte, so names and comments round-trip exactly.
QString text(const QByteArray &bytes)
{
    return QString::fromLatin1(bytes);
}

Eigen::Vector3d toVector(const float v[3])
{
    return {v[0], v[1], v[2]};
}

void toFloats(const Eigen::Vector3d &v, float out[3])
{
    for (int i = 0; i < 3; ++i)
        out[i] = static_cast<float>(v[i]);
}

bool sameAsFloats(const Eigen::Vector3d &precise, const float stored[3])
{
    for (int i = 0; i < 3; ++i) {
        if (static_cast<float>(precise[i]) != stored[i])
            return false;
    }
    return true;
}

std::vector<AnimationKey> keys(const QList<Ms3dKey> &in)
{
    std::vector<AnimationKey> out;
    out.reserve(in.size());
    for (const Ms3dKey &k : in)
        out.push_back({k.time, {k.v[0], k.v[1], k.v[2]}});
    return out;
}

QList<Ms3dKey> keys(const std::vector<AnimationKey> &in)
{
    QList<Ms3dKey> out;
    out.reserve(static_cast<qsizetype>(in.size()));
    for (const AnimationKey &k : in)
        out.push_back({k.time, {k.value[0], k.value[1], k.value[2]}});
    return out;
}

/// The file's mesh, built straight into `*out` (OpenMesh meshes cannot be moved, only copied).
/// A warning about duplicated corners goes to position `warningAt` of `warnings`.
void buildMesh(const Ms3dFile &file, Mesh *out, QStringList *warnings, qsizetype warningAt)
{
    MeshBuilder builder(static_cast<int>(file.vertices.size()),
                        static_cast<int>(file.triangles.size()));
    for (const Ms3dVertex &v : file.vertices)
        builder.addVertex({v.position[0], v.position[1], v.position[2]});
    for (const Ms3dTriangle &t : file.triangles) {
        std::array<OpenMesh::Vec3f, 3> normals;
        std::array<OpenMesh::Vec2f, 3> uvs;
        for (int k = 0; k < 3; ++k) {
            normals[k] = {t.normals[k][0], t.normals[k][1], t.normals[k][2]};
            uvs[k] = {t.s[k], t.t[k]};
        }
        builder.addTriangle(t.vertexIndices[0], t.vertexIndices[1], t.vertexIndices[2], &normals,
                            &uvs);
    }
    if (builder.duplicatedTriangles() > 0 && warnings)
        warnings->insert(
            warningAt, QCoreApplication::translate(
                           "Ms3dFormat",
                           "%n triangle(s) share edges or corners in a way a manifold mesh cannot; "
                           "they were kept with their own copies of the corners",
                           nullptr, builder.duplicatedTriangles()));
    builder.finish(out);
    Mesh &mesh = *out;
    auto vflags = meshprops::vertexFlags(mesh);
    for (qsizetype v = 0; v < file.vertices.size(); ++v)
        vflags[v] = file.vertices[v].flags;
    auto source = meshprops::sourceVertex(mesh);
    for (size_t v = file.vertices.size(); v < mesh.n_vertices(); ++v)
        vflags[v] = file.vertices[source[v]].flags;
    auto fflags = meshprops::faceFlags(mesh);
    auto smoothing = meshprops::smoothingGroup(mesh);
    auto group = meshprops::faceGroup(mesh);
    for (qsizetype t = 0; t < file.triangles.size(); ++t) {
        fflags[t] = file.triangles[t].flags;
        smoothing[t] = file.triangles[t].smoothingGroup;
        group[t] = file.triangles[t].groupIndex;
    }
}

/// The weights as the file stored them, when they still decode to the same influences (same
/// joints in the same slots, same percents) and name only joints that exist: MilkShape writes
/// the same weights in several ways, and an unchanged file must be written back as it was.
void reuseStoredWeights(const meshprops::StoredMs3dWeights &stored, const Ms3dInfluence *influences,
                        int n, int jointCount, Ms3dEncodedWeights *encoded)
{
    Ms3dVertexExtraRecord extra;
    std::copy_n(stored.boneIds, 3, extra.boneIds);
    std::copy_n(stored.weights, 3, extra.weights);
    const Ms3dInfluences decoded = decodeMs3dInfluences(stored.boneId, &extra, 100);
    if (decoded.count != n || stored.boneId >= jointCount)
        return;
    for (int k = 0; k < 3; ++k) {
        if (stored.boneIds[k] >= jointCount)
            return;
    }
    for (int k = 0; k < n; ++k) {
        if (decoded.items[k].joint != influences[k].joint ||
            decoded.items[k].weight != influences[k].weight)
            return;
    }
    encoded->boneId = stored.boneId;
    std::copy_n(stored.boneIds, 3, encoded->boneIds);
    std::copy_n(stored.weights, 3, encoded->weights);
}

/// True when the document holds something only Marionette's block can carry.
bool hasMarionetteData(const DocumentContent &content)
{
    if (!content.referenceImages.empty() || !content.hanimTemplate.isEmpty() ||
        content.inHanimFrame || content.unitsPerMetre != 1.0 ||
        !content.animation.namedPoses.empty())
        return true;
    for (const RigJoint &j : content.rig.joints()) {
        float offset[3], rest[3];
        toFloats(j.offset, offset);
        toFloats(j.restRotation, rest);
        if (!j.hanimName.isEmpty() || j.type != JointType::Ball || j.limits != DofLimits() ||
            !j.pose.isZero(0) || j.axis != Eigen::Vector3d::UnitX() ||
            toVector(offset) != j.offset || toVector(rest) != j.restRotation)
            return true;
    }
    return false;
}

} // namespace

bool ms3dToContent(const Ms3dFile &file, const QString &fileName, DocumentContent *out,
                   IoError *error, QStringList *warnings)
{
    QList<int> parents;
    if (!resolveMs3dParents(file, fileName, &parents, error, nullptr))
        return false;
    for (qsizetype i = 0; i < parents.size(); ++i) {
        if (parents[i] > i) {
            // The rig keeps parents first (MilkShape's viewer needs it): the save changes the
            // file's joint order, so say so now.
            if (warnings)
                warnings->append(QCoreApplication::translate(
                    "Ms3dFormat", "joints were reordered so that each parent comes before its "
                                  "children; saving writes them in that order"));
            break;
        }
    }

    DocumentContent content;
    // The mesh is built last, straight into *out, once nothing can fail any more; its warning
    // keeps its place first in the list.
    const qsizetype meshWarningAt = warnings ? warnings->size() : 0;
    if (!file.unparsedTail.isEmpty() && warnings)
        warnings->append(QCoreApplication::translate(
                             "Ms3dFormat",
                             "%1 bytes at the end of the file were not understood and will not "
                             "be saved again")
                             .arg(file.unparsedTail.size()));

    // Materials and groups, with their comments.
    for (const Ms3dMaterial &m : file.materials) {
        Material material;
        material.name = text(m.name);
        std::copy_n(m.ambient, 4, material.ambient.begin());
        std::copy_n(m.diffuse, 4, material.diffuse.begin());
        std::copy_n(m.specular, 4, material.specular.begin());
        std::copy_n(m.emissive, 4, material.emissive.begin());
        material.shininess = m.shininess;
        material.transparency = m.transparency;
        material.mode = m.mode;
        material.texture = text(m.texture);
        material.alphaMap = text(m.alphaMap);
        content.materials.push_back(material);
    }
    for (const Ms3dGroup &g : file.groups) {
        MeshGroup group;
        group.name = text(g.name);
        group.flags = g.flags;
        group.materialIndex = g.materialIndex;
        group.triangleOrder.assign(g.triangleIndices.begin(), g.triangleIndices.end());
        content.groups.push_back(group);
    }
    // A name that fills its whole 32-byte field (no NUL) cannot be written again: cut to 31, so
    // the document can always be saved (nothing else changes; the warning says what did).
    {
        QStringList names, renamed;
        for (const MeshGroup &g : content.groups)
            names << g.name;
        names = Ms3dNames::fixed(names, false, &renamed);
        for (size_t g = 0; g < content.groups.size(); ++g)
            content.groups[g].name = names[qsizetype(g)];
        names.clear();
        for (const Material &m : content.materials)
            names << m.name;
        names = Ms3dNames::fixed(names, false, &renamed);
        for (size_t m = 0; m < content.materials.size(); ++m)
            content.materials[m].name = names[qsizetype(m)];
        if (!renamed.isEmpty() && warnings)
            warnings->append(QCoreApplication::translate(
                                 "Ms3dFormat", "names cut to the 31 characters MS3D can store: %1")
                                 .arg(renamed.join(QStringLiteral(", "))));
    }
    // A group's list must name exactly the triangles that say they are in it (MilkShape's own
    // files always do); otherwise saving rebuilds the lists from the triangles, and says so now.
    {
        std::vector<std::vector<int>> ofGroup(content.groups.size());
        for (qsizetype t = 0; t < file.triangles.size(); ++t) {
            const int g = file.triangles[t].groupIndex;
            if (g < static_cast<int>(ofGroup.size()))
                ofGroup[g].push_back(static_cast<int>(t));
        }
        int inconsistent = 0;
        for (size_t g = 0; g < content.groups.size(); ++g) {
            std::vector<int> listed = content.groups[g].triangleOrder;
            std::sort(listed.begin(), listed.end());
            inconsistent += listed != ofGroup[g] ? 1 : 0;
        }
        if (inconsistent > 0 && warnings)
            warnings->append(QCoreApplication::translate(
                "Ms3dFormat",
                "%n group triangle list(s) do not match the triangles' groups; they will be "
                "rebuilt from the triangles when saved",
                nullptr, inconsistent));
    }
    for (const Ms3dComment &c : file.comments.groupComments)
        content.groups[c.index].comment = text(c.text);
    for (const Ms3dComment &c : file.comments.materialComments)
        content.materials[c.index].comment = text(c.text);

    // Marionette's own data, if the model comment carries it.
    MarionetteBlock block;
    QByteArray userComment = file.comments.modelComment;
    const bool hasBlock =
        file.comments.hasModelComment &&
        MarionetteBlock::extract(file.comments.modelComment, &userComment, &block, warnings);
    // Matched by name: the k-th entry of a name goes to the k-th joint bearing it (a file with
    // duplicate names would otherwise give every duplicate the same data).
    QHash<QString, QList<const MarionetteJointData *>> jointData;
    for (const MarionetteJointData &j : block.joints)
        jointData[j.name].append(&j);

    // Joint names as MS3D needs them: unique (parents are found by name) and storable. The
    // first joint of a name keeps it (children named it as their parent and were attached to
    // it), later ones become "B.001", ...
    QStringList fileNames;
    for (const Ms3dJoint &fj : file.joints)
        fileNames << text(fj.name);
    QStringList renamed;
    const QStringList jointNames = Ms3dNames::fixed(fileNames, true, &renamed);
    if (!renamed.isEmpty() && warnings)
        warnings->append(QCoreApplication::translate(
                             "Ms3dFormat",
                             "joint names were changed so that each is unique and MS3D can store "
                             "it (children attach to the first joint of a repeated name): %1")
                             .arg(renamed.join(QStringLiteral(", "))));
    QHash<QString, int> occurrences;

    // Joints: JointId = file index + 1, so weights and comments map without a table.
    std::vector<RigJoint> joints;
    joints.reserve(file.joints.size());
    for (qsizetype i = 0; i < file.joints.size(); ++i) {
        const Ms3dJoint &fj = file.joints[i];
        RigJoint j;
        j.id = JointId{static_cast<std::uint32_t>(i + 1)};
        j.name = jointNames[i];
        const QString fileName = fileNames[i];
        const int occurrence = occurrences[fileName]++;
        if (parents[i] >= 0) {
            j.parent = JointId{static_cast<std::uint32_t>(parents[i] + 1)};
            // Matched ignoring case: the file's spelling is kept for writing back.
            if (fj.parentName != file.joints[parents[i]].name)
                j.unresolvedParentName = text(fj.parentName);
        } else if (!fj.parentName.isEmpty()) {
            j.unresolvedParentName = text(fj.parentName);
        }
        j.offset = toVector(fj.position);
        j.restRotation = toVector(fj.rotation);
        j.ms3dFlags = fj.flags;
        // Bit for bit: a colour of -0.0 or a NaN is not the default and is written back as read
        // (found by fuzz_ms3ddocument).
        if (file.jointExtra.present && i < file.jointExtra.colors.size() &&
            std::memcmp(file.jointExtra.colors[i].data(), RigJoint::kDefaultColor.data(),
                        sizeof(RigJoint::kDefaultColor)) != 0) {
            j.color = file.jointExtra.colors[i];
            j.hasColor = true;
        }
        if (const MarionetteJointData *d = jointData.value(fileName).value(occurrence)) {
            j.hanimName = d->hanimName;
            j.type = d->type;
            j.axis = d->axis;
            j.limits = d->limits;
            j.pose = d->pose;
            // Full precision only while the MS3D fields were not changed by another tool.
            if (sameAsFloats(d->offset, fj.position))
                j.offset = d->offset;
            if (sameAsFloats(d->restRotation, fj.rotation))
                j.restRotation = d->restRotation;
        }
        JointKeys k{keys(fj.rotationKeys), keys(fj.translationKeys)};
        if (!k.rotation.empty() || !k.translation.empty())
            content.animation.keys.insert(j.id, std::move(k));
        joints.push_back(std::move(j));
    }
    for (const Ms3dComment &c : file.comments.jointComments)
        joints[c.index].comment = text(c.text);
    QString rigProblem;
    if (!content.rig.setJoints(std::move(joints), &rigProblem)) {
        if (error)
            *error = {fileName, QStringLiteral("joints"), -1, rigProblem};
        return false;
    }
    content.animation.fps = file.keyframer.fps;
    content.animation.currentTime = file.keyframer.currentTime;
    content.animation.totalFrames = file.keyframer.totalFrames;

    Ms3dModelInfo &info = content.ms3d;
    info.version = file.version;
    if (file.modelExtra.present) {
        info.jointSize = file.modelExtra.jointSize;
        info.transparencyMode = file.modelExtra.transparencyMode;
        info.alphaRef = file.modelExtra.alphaRef;
    }
    info.hasModelComment = file.comments.hasModelComment && (!hasBlock || !userComment.isEmpty());
    info.modelComment = text(userComment);
    info.vertexExtraSubVersion = file.vertexExtra.present ? file.vertexExtra.subVersion : 0;
    info.optionalBlocks = file.modelExtra.present    ? 4
                          : file.jointExtra.present  ? 3
                          : file.vertexExtra.present ? 2
                          : file.comments.present    ? 1
                                                     : 0;

    if (hasBlock) {
        content.hanimTemplate = block.hanimTemplate;
        content.inHanimFrame = block.inHanimFrame;
        content.unitsPerMetre = block.unitsPerMetre;
        content.animation.namedPoses = block.namedPoses;
        for (const ReferenceImage &image : block.referenceImages) {
            if (image.decode().isNull() && warnings)
                warnings->append(
                    QCoreApplication::translate(
                        "Ms3dFormat",
                        "reference image '%1' (%2 view) cannot be decoded as an image; "
                        "it is kept but not shown")
                        .arg(image.name, referenceViewName(image.view)));
            content.referenceImages.push_back(image);
        }
    }
    *out = std::move(content);
    buildMesh(file, &out->mesh, warnings, meshWarningAt);

    // Weights: the codec's decode is the one rule (see ms3dweights.h).
    {
        auto weights = meshprops::weights(out->mesh);
        const int scale = ms3dWeightScale(file.vertexExtra);
        // Models reuse a few hundred stored weight records over thousands of vertices: each
        // distinct record is decoded once (the decode is a pure function of boneId and the
        // record; a small direct-mapped cache keyed by their 7 bytes).
        struct Decoded
        {
            quint64 key = ~quint64(0); // no real key has 0xff in its "has a record" byte
            SkinInfluences value;
        };
        std::vector<Decoded> cache(1024);
        for (qsizetype v = 0; v < file.vertices.size(); ++v) {
            const qint8 bone = file.vertices[v].boneId;
            const Ms3dVertexExtraRecord *extra =
                file.vertexExtra.present && v < file.vertexExtra.records.size()
                    ? &file.vertexExtra.records[v]
                    : nullptr;
            quint64 key = quint8(bone);
            if (extra) {
                key |= quint64(1) << 8;
                for (int k = 0; k < 3; ++k)
                    key |= quint64(quint8(extra->boneIds[k])) << (16 + 8 * k) |
                           quint64(extra->weights[k]) << (40 + 8 * k);
            }
            Decoded &slot = cache[(key * 0x9E3779B97F4A7C15ull) >> 54];
            if (slot.key != key) {
                const Ms3dInfluences influences = decodeMs3dInfluences(bone, extra, scale);
                slot.key = key;
                slot.value = SkinInfluences();
                for (int k = 0; k < influences.count; ++k) {
                    slot.value.joints[k] =
                        JointId{static_cast<std::uint32_t>(influences.items[k].joint + 1)};
                    slot.value.weights[k] = influences.items[k].weight;
                }
            }
            weights[v] = slot.value;
        }
        auto source = meshprops::sourceVertex(out->mesh);
        for (size_t v = file.vertices.size(); v < out->mesh.n_vertices(); ++v)
            weights[v] = weights[source[v]];
        // The stored bytes, for writing them back unchanged (percent scale only: sub-version 1
        // weights on the 0..255 scale are always re-encoded as percents).
        if (file.vertexExtra.present && scale == 100) {
            auto stored = meshprops::storedMs3dWeights(out->mesh);
            for (qsizetype v = 0; v < file.vertices.size(); ++v) {
                meshprops::StoredMs3dWeights &s = stored[v];
                s.boneId = file.vertices[v].boneId;
                if (v < file.vertexExtra.records.size()) {
                    const Ms3dVertexExtraRecord &r = file.vertexExtra.records[v];
                    std::copy_n(r.boneIds, 3, s.boneIds);
                    std::copy_n(r.weights, 3, s.weights);
                }
                s.present = 1;
            }
        }
    }
    return true;
}

bool contentToMs3d(const DocumentContent &content, Ms3dFile *out, QString *problem,
                   QStringList *warnings)
{
    auto fail = [problem](const QString &message) {
        if (problem)
            *problem = message;
        return false;
    };
    const Mesh &mesh = content.mesh;
    const Rig &rig = content.rig;
    const int vertexCount = meshprops::sourceVertexCount(mesh);
    if (vertexCount > Ms3dLimits::MaxVertices)
        return fail(QCoreApplication::translate("Ms3dFormat", "%1 vertices: MS3D holds at most %2")
                        .arg(vertexCount)
                        .arg(Ms3dLimits::MaxVertices));
    if (static_cast<int>(mesh.n_faces()) > Ms3dLimits::MaxTriangles)
        return fail(QCoreApplication::translate("Ms3dFormat", "%1 triangles: MS3D holds at most %2")
                        .arg(mesh.n_faces())
                        .arg(Ms3dLimits::MaxTriangles));
    if (rig.jointCount() > Ms3dLimits::MaxJoints)
        return fail(QCoreApplication::translate("Ms3dFormat", "%1 joints: MS3D holds at most %2")
                        .arg(rig.jointCount())
                        .arg(Ms3dLimits::MaxJoints));
    if (static_cast<int>(content.materials.size()) > Ms3dLimits::MaxMaterials)
        return fail(QCoreApplication::translate("Ms3dFormat", "%1 materials: MS3D holds at most %2")
                        .arg(content.materials.size())
                        .arg(Ms3dLimits::MaxMaterials));
    // Triangles need a group to be in; a file without triangles may have none (and keeps it so).
    const int groupCount = mesh.n_faces() == 0 && content.groups.empty()
                               ? 0
                               : std::max<int>(1, static_cast<int>(content.groups.size()));
    if (groupCount > Ms3dLimits::MaxGroups)
        return fail(QCoreApplication::translate("Ms3dFormat", "%1 groups: MS3D holds at most %2")
                        .arg(groupCount)
                        .arg(Ms3dLimits::MaxGroups));

    auto latin1 = [&](const QString &s, int maxLength, const QString &what, QByteArray *bytes) {
        for (QChar c : s) {
            if (c.unicode() > 0xff || c.unicode() == 0)
                return fail(
                    QCoreApplication::translate(
                        "Ms3dFormat", "%1 '%2' has characters MS3D cannot store (Latin-1 only)")
                        .arg(what, s));
        }
        *bytes = s.toLatin1();
        if (bytes->size() > maxLength)
            return fail(QCoreApplication::translate(
                            "Ms3dFormat", "%1 '%2' is longer than %3 characters, the MS3D limit")
                            .arg(what, s)
                            .arg(maxLength));
        return true;
    };

    Ms3dFile file;
    file.version = 4;

    // Vertices: only the file's own; duplicates map back to them.
    const auto weights = meshprops::weights(mesh);
    const auto vflags = meshprops::vertexFlags(mesh);
    const auto source = meshprops::sourceVertex(mesh);
    auto sourceOf = [&](int v) { return v >= vertexCount && !source.empty() ? source[v] : v; };
    std::vector<int> jointIndex; // JointId value → rig index
    for (int i = 0; i < rig.jointCount(); ++i) {
        const std::uint32_t id = rig.joints()[i].id.value;
        if (jointIndex.size() <= id)
            jointIndex.resize(id + 1, -1);
        jointIndex[id] = i;
    }
    file.vertices.resize(vertexCount);
    file.vertexExtra.present = true;
    file.vertexExtra.subVersion = 2;
    file.vertexExtra.records.resize(vertexCount);
    int notWholePercent = -1;
    bool multiInfluence = false;
    const auto stored = meshprops::storedMs3dWeights(mesh);
    for (int v = 0; v < vertexCount; ++v) {
        Ms3dVertex &fv = file.vertices[v];
        const OpenMesh::Vec3f p = mesh.point(Mesh::VertexHandle(v));
        fv.position[0] = p[0];
        fv.position[1] = p[1];
        fv.position[2] = p[2];
        fv.flags = vflags.empty() ? 0 : vflags[v];
        if (weights.empty())
            continue;
        const SkinInfluences &w = weights[v];
        Ms3dInfluence influences[SkinInfluences::kMaxInfluences];
        const int n = w.count();
        for (int k = 0; k < n; ++k) {
            const std::uint32_t id = w.joints[k].value;
            const int index = id < jointIndex.size() ? jointIndex[id] : -1;
            if (index < 0)
                return fail(
                    QCoreApplication::translate(
                        "Ms3dFormat", "vertex %1 is weighted to a joint that does not exist")
                        .arg(v));
            influences[k] = {index, w.weights[k]};
        }
        if (notWholePercent < 0 && !w.isQuantisedToPercent())
            notWholePercent = v;
        multiInfluence = multiInfluence || n > 1;
        Ms3dEncodedWeights encoded = encodeMs3dInfluences(influences, n);
        if (v < static_cast<int>(stored.size()) && stored[v].present)
            reuseStoredWeights(stored[v], influences, n, rig.jointCount(), &encoded);
        fv.boneId = encoded.boneId;
        Ms3dVertexExtraRecord &extra = file.vertexExtra.records[v];
        std::copy_n(encoded.boneIds, 3, extra.boneIds);
        std::copy_n(encoded.weights, 3, extra.weights);
    }
    if (notWholePercent >= 0)
        return fail(QCoreApplication::translate(
                        "Ms3dFormat",
                        "vertex %1 has weights that are not whole percents; MS3D stores whole "
                        "percents (quantise the weights first)")
                        .arg(notWholePercent));

    // Triangles, corners in file order (fv_range order), per-corner normals and UVs.
    const auto fflags = meshprops::faceFlags(mesh);
    const auto smoothing = meshprops::smoothingGroup(mesh);
    const auto faceGroup = meshprops::faceGroup(mesh);
    file.triangles.resize(static_cast<qsizetype>(mesh.n_faces()));
    for (auto f : mesh.faces()) {
        Ms3dTriangle &t = file.triangles[f.idx()];
        int k = 0;
        for (auto v : mesh.fv_range(f)) {
            if (k == 3)
                break;
            t.vertexIndices[k] = static_cast<quint16>(sourceOf(v.idx()));
            for (auto h : mesh.fh_range(f)) {
                if (mesh.to_vertex_handle(h) != v)
                    continue;
                const auto n = mesh.normal(h);
                const auto uv = mesh.texcoord2D(h);
                t.normals[k][0] = n[0];
                t.normals[k][1] = n[1];
                t.normals[k][2] = n[2];
                t.s[k] = uv[0];
                t.t[k] = uv[1];
            }
            ++k;
        }
        t.flags = fflags.empty() ? 0 : fflags[f.idx()];
        t.smoothingGroup = smoothing.empty() ? 1 : smoothing[f.idx()];
        const int g = faceGroup.empty() ? 0 : faceGroup[f.idx()];
        t.groupIndex = static_cast<quint8>(g >= 0 && g < groupCount ? g : 0);
    }

    // Groups: keep the file's listing order while it still describes the same faces.
    std::vector<std::vector<int>> facesOfGroup(groupCount);
    for (qsizetype t = 0; t < file.triangles.size(); ++t)
        facesOfGroup[file.triangles[t].groupIndex].push_back(static_cast<int>(t));
    for (int g = 0; g < groupCount; ++g) {
        Ms3dGroup group;
        const MeshGroup *mg =
            g < static_cast<int>(content.groups.size()) ? &content.groups[g] : nullptr;
        if (mg) {
            if (!latin1(mg->name, Ms3dLimits::MaxNameLength,
                        QCoreApplication::translate("Ms3dFormat", "Group name"), &group.name))
                return false;
            group.flags = mg->flags;
            group.materialIndex = static_cast<qint8>(
                mg->materialIndex >= 0 &&
                        mg->materialIndex < static_cast<int>(content.materials.size())
                    ? mg->materialIndex
                    : -1);
        } else {
            group.name = "mesh";
        }
        std::vector<int> listed = mg ? mg->triangleOrder : std::vector<int>{};
        std::vector<int> sortedListed = listed;
        std::sort(sortedListed.begin(), sortedListed.end());
        if (sortedListed != facesOfGroup[g])
            listed = facesOfGroup[g];
        if (listed.size() > static_cast<size_t>(Ms3dLimits::MaxGroupTriangles))
            return fail(
                QCoreApplication::translate(
                    "Ms3dFormat", "group %1 has %2 triangles: MS3D holds at most %3 per group")
                    .arg(g)
                    .arg(listed.size())
                    .arg(Ms3dLimits::MaxGroupTriangles));
        for (int t : listed)
            group.triangleIndices.push_back(static_cast<quint16>(t));
        if (mg && !mg->comment.isEmpty())
            file.comments.groupComments.push_back({g, mg->comment.toLatin1()});
        file.groups.push_back(group);
    }

    for (int m = 0; m < static_cast<int>(content.materials.size()); ++m) {
        const Material &mat = content.materials[m];
        Ms3dMaterial fm;
        if (!latin1(mat.name, Ms3dLimits::MaxNameLength,
                    QCoreApplication::translate("Ms3dFormat", "Material name"), &fm.name) ||
            !latin1(mat.texture, Ms3dLimits::MaxPathLength,
                    QCoreApplication::translate("Ms3dFormat", "Texture path"), &fm.texture) ||
            !latin1(mat.alphaMap, Ms3dLimits::MaxPathLength,
                    QCoreApplication::translate("Ms3dFormat", "Alpha map path"), &fm.alphaMap))
            return false;
        std::copy(mat.ambient.begin(), mat.ambient.end(), fm.ambient);
        std::copy(mat.diffuse.begin(), mat.diffuse.end(), fm.diffuse);
        std::copy(mat.specular.begin(), mat.specular.end(), fm.specular);
        std::copy(mat.emissive.begin(), mat.emissive.end(), fm.emissive);
        fm.shininess = mat.shininess;
        fm.transparency = mat.transparency;
        fm.mode = mat.mode;
        if (!mat.comment.isEmpty())
            file.comments.materialComments.push_back({m, mat.comment.toLatin1()});
        file.materials.push_back(fm);
    }

    file.keyframer = {content.animation.fps, content.animation.currentTime,
                      content.animation.totalFrames};

    // Joints in rig order (parents first, which MilkShape's viewer needs).
    MarionetteBlock block;
    block.hanimTemplate = content.hanimTemplate;
    block.inHanimFrame = content.inHanimFrame;
    block.unitsPerMetre = content.unitsPerMetre;
    block.referenceImages = content.referenceImages;
    block.namedPoses = content.animation.namedPoses;
    file.jointExtra.present = true;
    file.jointExtra.subVersion = 1;
    for (int i = 0; i < rig.jointCount(); ++i) {
        const RigJoint &j = rig.joints()[i];
        Ms3dJoint fj;
        if (!latin1(j.name, Ms3dLimits::MaxNameLength,
                    QCoreApplication::translate("Ms3dFormat", "Joint name"), &fj.name))
            return false;
        if (fj.name.isEmpty())
            return fail(QCoreApplication::translate(
                            "Ms3dFormat", "joint %1 has no name; MS3D refers to joints by name")
                            .arg(i));
        if (const RigJoint *parent = rig.joint(j.parent)) {
            const bool fileSpelling =
                !j.unresolvedParentName.isEmpty() && j.unresolvedParentName != parent->name &&
                j.unresolvedParentName.compare(parent->name, Qt::CaseInsensitive) == 0 &&
                rig.findByName(j.unresolvedParentName).isValid() == false;
            fj.parentName = (fileSpelling ? j.unresolvedParentName : parent->name).toLatin1();
        } else if (!j.unresolvedParentName.isEmpty()) {
            // Kept for a faithful round trip only while it still names no joint: a joint renamed
            // to it since must not become this joint's parent at the next load (as the reader
            // resolves, case-insensitively too).
            bool wouldResolve = false;
            for (const RigJoint &other : rig.joints())
                wouldResolve = wouldResolve ||
                               other.name.compare(j.unresolvedParentName, Qt::CaseInsensitive) == 0;
            if (!wouldResolve)
                fj.parentName = j.unresolvedParentName.toLatin1().left(Ms3dLimits::MaxNameLength);
            else if (warnings)
                warnings->append(QCoreApplication::translate(
                                     "Ms3dFormat",
                                     "joint '%1' is saved as a root: the parent '%2' its file "
                                     "named was not found, and a joint of that name exists now")
                                     .arg(j.name, j.unresolvedParentName));
        }
        fj.flags = j.ms3dFlags;
        toFloats(j.offset, fj.position);
        toFloats(j.restRotation, fj.rotation);
        if (const auto it = content.animation.keys.constFind(j.id);
            it != content.animation.keys.cend()) {
            if (it->rotation.size() > Ms3dLimits::MaxKeysPerChannel ||
                it->translation.size() > Ms3dLimits::MaxKeysPerChannel)
                return fail(QCoreApplication::translate(
                                "Ms3dFormat", "joint '%1' has more than %2 keys in a channel")
                                .arg(j.name)
                                .arg(Ms3dLimits::MaxKeysPerChannel));
            fj.rotationKeys = keys(it->rotation);
            fj.translationKeys = keys(it->translation);
        }
        if (!j.comment.isEmpty())
            file.comments.jointComments.push_back({i, j.comment.toLatin1()});
        file.jointExtra.colors.push_back(j.hasColor ? j.color : RigJoint::kDefaultColor);
        file.joints.push_back(fj);
        block.joints.push_back(
            {j.name, j.hanimName, j.type, j.axis, j.limits, j.pose, j.offset, j.restRotation});
    }

    const Ms3dModelInfo &info = content.ms3d;
    file.comments.present = true;
    file.comments.subVersion = 1;
    const QByteArray userComment = info.modelComment.toLatin1();
    // A plain MilkShape model opened and saved again gets no block: its comments stay as they were.
    const bool needsBlock = hasMarionetteData(content);
    file.comments.modelComment =
        MarionetteBlock::join(userComment, needsBlock ? block.encode() : QByteArray());
    file.comments.hasModelComment = needsBlock || info.hasModelComment || !userComment.isEmpty();
    file.modelExtra.present = true;
    file.modelExtra.subVersion = 1;
    file.modelExtra.jointSize = info.jointSize;
    file.modelExtra.transparencyMode = info.transparencyMode;
    file.modelExtra.alphaRef = info.alphaRef;

    // The optional blocks the source file had, and any later one the content needs.
    int blocks = std::clamp(info.optionalBlocks, 0, 4);
    bool anyColour = false;
    for (const RigJoint &j : rig.joints())
        anyColour = anyColour || j.hasColor;
    if (info.jointSize != 1.0f || info.transparencyMode != 0 || info.alphaRef != 0.5f)
        blocks = 4;
    else if (anyColour)
        blocks = std::max(blocks, 3);
    else if (multiInfluence)
        blocks = std::max(blocks, 2);
    else if (!file.comments.isEmpty())
        blocks = std::max(blocks, 1);
    file.comments.present = blocks >= 1;
    file.vertexExtra.present = blocks >= 2;
    if (!file.vertexExtra.present)
        file.vertexExtra.records.clear();
    file.jointExtra.present = blocks >= 3;
    if (!file.jointExtra.present)
        file.jointExtra.colors.clear();
    file.modelExtra.present = blocks >= 4;

    QString limitsProblem;
    if (!checkMs3dLimits(file, &limitsProblem))
        return fail(limitsProblem);
    *out = std::move(file);
    return true;
}

} // namespace marionette
