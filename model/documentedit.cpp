#include "documentedit.h"

#include "document.h"
#include "meshproperties.h"

#include <OpenMesh/Core/Utils/PropertyManager.hh>

#include <algorithm>
#include <utility>

namespace marionette {

namespace {

constexpr ChangeEvent::Parts kAllJointParts = ChangeEvent::Parts(
    ChangeEvent::JointNames | ChangeEvent::Hierarchy | ChangeEvent::RestTransforms |
    ChangeEvent::JointProperties | ChangeEvent::Limits | ChangeEvent::Pose);

} // namespace

DocumentEdit::DocumentEdit(Document &document) : m_document(document)
{
    m_document.beginEdit();
}

DocumentEdit::~DocumentEdit()
{
    m_document.endEdit();
}

const DocumentContent &DocumentEdit::content() const
{
    return *m_document.m_content;
}

DocumentContent &DocumentEdit::mutableContent() const
{
    return *m_document.m_content;
}

void DocumentEdit::touch(ChangeEvent::Parts parts, std::span<const JointId> joints,
                         std::span<const int> vertices)
{
    m_document.noteChange(parts, joints, vertices);
}

void DocumentEdit::swapRig(Rig &rig)
{
    std::swap(mutableContent().rig, rig);
    touch(kAllJointParts);
}

void DocumentEdit::swapJoints(std::vector<RigJoint> &joints, ChangeEvent::Parts parts)
{
    Rig &rig = mutableContent().rig;
    std::vector<JointId> ids;
    ids.reserve(joints.size());
    for (RigJoint &joint : joints) {
        const RigJoint *current = rig.joint(joint.id);
        if (!current)
            continue;
        RigJoint old = *current;
        if (rig.setJoint(joint)) {
            joint = std::move(old);
            ids.push_back(joint.id);
        }
    }
    touch(parts, ids);
}

void DocumentEdit::setJoints(std::span<const RigJoint> joints, ChangeEvent::Parts parts)
{
    Rig &rig = mutableContent().rig;
    std::vector<JointId> ids;
    ids.reserve(joints.size());
    for (const RigJoint &joint : joints) {
        if (rig.setJoint(joint))
            ids.push_back(joint.id);
    }
    touch(parts, ids);
}

void DocumentEdit::swapWeights(std::span<const int> vertices, std::span<SkinInfluences> weights)
{
    auto target = meshprops::weights(mutableContent().mesh);
    const size_t n = std::min(vertices.size(), weights.size());
    for (size_t i = 0; i < n; ++i) {
        const int v = vertices[i];
        if (v >= 0 && static_cast<size_t>(v) < target.size())
            std::swap(target[v], weights[i]);
    }
    syncDuplicateWeights();
    touch(ChangeEvent::Weights, {}, vertices.first(n));
}

void DocumentEdit::setWeights(std::span<const int> vertices,
                              std::span<const SkinInfluences> weights)
{
    auto target = meshprops::weights(mutableContent().mesh);
    const size_t n = std::min(vertices.size(), weights.size());
    for (size_t i = 0; i < n; ++i) {
        const int v = vertices[i];
        if (v >= 0 && static_cast<size_t>(v) < target.size())
            target[v] = weights[i];
    }
    syncDuplicateWeights();
    touch(ChangeEvent::Weights, {}, vertices.first(n));
}

void DocumentEdit::swapAllWeights(std::vector<SkinInfluences> &weights)
{
    Mesh &mesh = mutableContent().mesh;
    OpenMesh::VPropHandleT<SkinInfluences> handle;
    const bool had = mesh.get_property_handle(handle, meshprops::kWeights);
    std::vector<SkinInfluences> current;
    if (had)
        current.assign(meshprops::weights(std::as_const(mesh)).begin(),
                       meshprops::weights(std::as_const(mesh)).end());
    if (weights.empty()) {
        if (had)
            mesh.remove_property(handle);
    } else {
        auto target = meshprops::weights(mesh);
        std::copy_n(weights.begin(), std::min(weights.size(), target.size()), target.begin());
    }
    weights = std::move(current);
    syncDuplicateWeights();
    touch(ChangeEvent::Weights);
}

void DocumentEdit::syncDuplicateWeights()
{
    // Vertices past the source count are corner copies of faces OpenMesh could not share; they
    // must always carry their source vertex's weights.
    Mesh &mesh = mutableContent().mesh;
    const int sources = meshprops::sourceVertexCount(mesh);
    if (sources >= static_cast<int>(mesh.n_vertices()))
        return;
    auto weights = meshprops::weights(mesh);
    auto source = meshprops::sourceVertex(mesh);
    for (size_t v = sources; v < weights.size(); ++v) {
        const int s = source[v];
        if (s >= 0 && s < sources)
            weights[v] = weights[s];
    }
}

void DocumentEdit::swapMesh(Mesh &mesh, std::vector<MeshGroup> &groups,
                            std::vector<Material> &materials)
{
    DocumentContent &content = mutableContent();
    std::swap(content.mesh, mesh);
    std::swap(content.groups, groups);
    std::swap(content.materials, materials);
    touch(ChangeEvent::MeshGeometry | ChangeEvent::MeshTopology | ChangeEvent::Weights |
          ChangeEvent::Selection | ChangeEvent::Materials);
}

bool DocumentEdit::swapGeometry(MeshGeometry &geometry)
{
    Mesh &mesh = mutableContent().mesh;
    MeshGeometry current = MeshGeometry::capture(mesh);
    if (!geometry.applyTo(mesh))
        return false;
    geometry = std::move(current);
    touch(ChangeEvent::MeshGeometry);
    return true;
}

void DocumentEdit::setPoints(std::span<const int> vertices, std::span<const OpenMesh::Vec3f> points)
{
    Mesh &mesh = mutableContent().mesh;
    const size_t n = std::min(vertices.size(), points.size());
    const int count = static_cast<int>(mesh.n_vertices());
    for (size_t i = 0; i < n; ++i) {
        if (vertices[i] >= 0 && vertices[i] < count)
            mesh.set_point(OpenMesh::VertexHandle(vertices[i]), points[i]);
    }
    touch(ChangeEvent::MeshGeometry, {}, vertices.first(n));
}

void DocumentEdit::swapGroupsAndMaterials(std::vector<MeshGroup> &groups,
                                          std::vector<Material> &materials)
{
    DocumentContent &content = mutableContent();
    std::swap(content.groups, groups);
    std::swap(content.materials, materials);
    touch(ChangeEvent::Materials);
}

std::span<std::uint8_t> DocumentEdit::vertexFlags()
{
    touch(ChangeEvent::Selection);
    return meshprops::vertexFlags(mutableContent().mesh);
}

std::span<std::uint16_t> DocumentEdit::faceFlags()
{
    touch(ChangeEvent::Selection);
    return meshprops::faceFlags(mutableContent().mesh);
}

void DocumentEdit::swapAnimation(Animation &animation)
{
    std::swap(mutableContent().animation, animation);
    touch(ChangeEvent::Animation);
}

void DocumentEdit::swapReferenceImage(ReferenceImage &image)
{
    for (ReferenceImage &existing : mutableContent().referenceImages) {
        if (existing.id == image.id) {
            std::swap(existing, image);
            touch(ChangeEvent::ReferenceImages);
            return;
        }
    }
}

void DocumentEdit::insertReferenceImage(int index, const ReferenceImage &image)
{
    auto &images = mutableContent().referenceImages;
    index = std::clamp(index, 0, static_cast<int>(images.size()));
    images.insert(images.begin() + index, image);
    m_document.m_nextReferenceImageId = std::max(m_document.m_nextReferenceImageId, image.id + 1);
    touch(ChangeEvent::ReferenceImages);
}

int DocumentEdit::removeReferenceImage(std::uint32_t id, ReferenceImage *removed)
{
    auto &images = mutableContent().referenceImages;
    auto it = std::find_if(images.begin(), images.end(),
                           [id](const ReferenceImage &image) { return image.id == id; });
    if (it == images.end())
        return -1;
    const int index = static_cast<int>(it - images.begin());
    if (removed)
        *removed = std::move(*it);
    images.erase(it);
    touch(ChangeEvent::ReferenceImages);
    return index;
}

void DocumentEdit::swapHanimInfo(QString &templateName, bool &inHanimFrame, double &unitsPerMetre)
{
    DocumentContent &content = mutableContent();
    std::swap(content.hanimTemplate, templateName);
    std::swap(content.inHanimFrame, inHanimFrame);
    std::swap(content.unitsPerMetre, unitsPerMetre);
    touch(ChangeEvent::Metadata);
}

void DocumentEdit::swapMs3dModelInfo(Ms3dModelInfo &info)
{
    std::swap(mutableContent().ms3d, info);
    touch(ChangeEvent::Metadata);
}

} // namespace marionette
