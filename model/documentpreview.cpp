#include "documentpreview.h"

#include "document.h"
#include "documentedit.h"
#include "meshproperties.h"
#include "undohistory.h"

#include "commands/documentcommand.h"

#include <vector>

namespace marionette {

DocumentPreview::DocumentPreview(Document *document)
{
    if (!document || document->isInteracting())
        return;
    m_document = document;
    document->setPreview(this);
}

DocumentPreview::~DocumentPreview()
{
    revert();
}

void DocumentPreview::setJoints(std::span<const RigJoint> joints, ChangeEvent::Parts parts)
{
    if (!m_document)
        return;
    const Rig &rig = m_document->rig();
    for (const RigJoint &joint : joints) {
        if (const RigJoint *current = rig.joint(joint.id))
            m_joints.try_emplace(joint.id.value, *current);
    }
    m_jointParts |= parts;
    DocumentEdit edit(*m_document);
    edit.setJoints(joints, parts);
}

void DocumentPreview::setWeights(std::span<const int> vertices,
                                 std::span<const SkinInfluences> weights)
{
    if (!m_document)
        return;
    const std::span<const SkinInfluences> current = meshprops::weights(m_document->mesh());
    const size_t n = std::min(vertices.size(), weights.size());
    for (size_t i = 0; i < n; ++i) {
        const int v = vertices[i];
        if (v >= 0 && static_cast<size_t>(v) < m_document->mesh().n_vertices())
            m_weights.try_emplace(v, static_cast<size_t>(v) < current.size() ? current[v]
                                                                             : SkinInfluences{});
    }
    DocumentEdit edit(*m_document);
    edit.setWeights(vertices.first(n), weights.first(n));
}

void DocumentPreview::setPoints(std::span<const int> vertices,
                                std::span<const OpenMesh::Vec3f> points)
{
    if (!m_document)
        return;
    const Mesh &mesh = m_document->mesh();
    const size_t n = std::min(vertices.size(), points.size());
    for (size_t i = 0; i < n; ++i) {
        const int v = vertices[i];
        if (v >= 0 && static_cast<size_t>(v) < mesh.n_vertices())
            m_points.try_emplace(v, mesh.point(OpenMesh::VertexHandle(v)));
    }
    DocumentEdit edit(*m_document);
    edit.setPoints(vertices.first(n), points.first(n));
}

void DocumentPreview::setReferenceImage(const ReferenceImage &image)
{
    if (!m_document)
        return;
    const ReferenceImage *current = m_document->referenceImage(image.id);
    if (!current)
        return;
    m_images.try_emplace(image.id, *current);
    ReferenceImage value = image;
    DocumentEdit edit(*m_document);
    edit.swapReferenceImage(value);
}

void DocumentPreview::restore()
{
    DocumentEdit edit(*m_document);
    if (!m_joints.empty()) {
        std::vector<RigJoint> joints;
        joints.reserve(m_joints.size());
        for (auto &[id, joint] : m_joints)
            joints.push_back(std::move(joint));
        edit.setJoints(joints, m_jointParts);
    }
    if (!m_weights.empty()) {
        std::vector<int> vertices;
        std::vector<SkinInfluences> weights;
        vertices.reserve(m_weights.size());
        weights.reserve(m_weights.size());
        for (const auto &[v, w] : m_weights) {
            vertices.push_back(v);
            weights.push_back(w);
        }
        edit.setWeights(vertices, weights);
    }
    if (!m_points.empty()) {
        std::vector<int> vertices;
        std::vector<OpenMesh::Vec3f> points;
        vertices.reserve(m_points.size());
        points.reserve(m_points.size());
        for (const auto &[v, p] : m_points) {
            vertices.push_back(v);
            points.push_back(p);
        }
        edit.setPoints(vertices, points);
    }
    for (auto &[id, image] : m_images)
        edit.swapReferenceImage(image);
    m_joints.clear();
    m_weights.clear();
    m_points.clear();
    m_images.clear();
}

void DocumentPreview::revert()
{
    if (!m_document)
        return;
    restore();
    end();
}

void DocumentPreview::cancel()
{
    revert();
}

void DocumentPreview::detach()
{
    m_document = nullptr;
}

void DocumentPreview::end()
{
    Document *document = m_document;
    m_document = nullptr;
    document->setPreview(nullptr);
}

bool DocumentPreview::commit(const CommandFactory &makeCommand, QString *error)
{
    if (error)
        error->clear();
    if (!m_document)
        return false;
    Document *document = m_document;
    // One transaction from the original state to the command's result: the listeners see the
    // preview vanish and the command land as a single change.
    DocumentEdit edit(*document);
    restore();
    end();
    std::unique_ptr<DocumentCommand> command = makeCommand ? makeCommand() : nullptr;
    if (!command)
        return false;
    return pushCommand(std::move(command), error);
}

} // namespace marionette
