#include "document.h"

#include "meshproperties.h"

#include <QDataStream>
#include <QUndoStack>

#include <algorithm>
#include <bit>

namespace marionette {

Document::Document(QObject *parent)
    : QObject(parent), m_content(std::make_unique<DocumentContent>()),
      m_undoStack(std::make_unique<QUndoStack>())
{
    connect(m_undoStack.get(), &QUndoStack::cleanChanged, this,
            [this](bool clean) { Q_EMIT modifiedChanged(!clean); });
}

Document::~Document()
{
    // Commands may refer to the document while being destroyed: clear them first.
    m_undoStack->clear();
}

const ReferenceImage *Document::referenceImage(std::uint32_t id) const
{
    for (const ReferenceImage &image : m_content->referenceImages) {
        if (image.id == id)
            return &image;
    }
    return nullptr;
}

void Document::setFilePath(const QString &path)
{
    if (path == m_filePath)
        return;
    m_filePath = path;
    Q_EMIT filePathChanged(path);
}

bool Document::isModified() const
{
    return !m_undoStack->isClean();
}

void Document::markSaved()
{
    m_undoStack->setClean();
}

void Document::resetContent(DocumentContent content, const QString &filePath)
{
    resetContent(std::make_unique<DocumentContent>(std::move(content)), filePath);
}

void Document::resetContent(std::unique_ptr<DocumentContent> content, const QString &filePath)
{
    m_undoStack->clear();
    m_content = content ? std::move(content) : std::make_unique<DocumentContent>();
    m_nextReferenceImageId = 1;
    for (const ReferenceImage &image : m_content->referenceImages)
        m_nextReferenceImageId = std::max(m_nextReferenceImageId, image.id + 1);
    setFilePath(filePath);
    emitChanged(ChangeEvent::Everything);
    Q_EMIT modifiedChanged(false);
}

void Document::swapMesh(Mesh &mesh, std::vector<MeshGroup> &groups,
                        std::vector<Material> &materials)
{
    std::swap(m_content->mesh, mesh);
    std::swap(m_content->groups, groups);
    std::swap(m_content->materials, materials);
    emitChanged(ChangeEvent::MeshGeometry | ChangeEvent::MeshTopology | ChangeEvent::Weights |
                ChangeEvent::Materials);
}

bool Document::setMeshGeometry(const MeshGeometry &geometry)
{
    if (!geometry.applyTo(m_content->mesh))
        return false;
    emitChanged(ChangeEvent::MeshGeometry);
    return true;
}

void Document::setRig(const Rig &rig)
{
    m_content->rig = rig;
    emitChanged(ChangeEvent::RigStructure | ChangeEvent::JointData | ChangeEvent::Pose);
}

void Document::setJoints(std::span<const RigJoint> joints, ChangeEvent::Parts parts)
{
    std::vector<JointId> ids;
    ids.reserve(joints.size());
    for (const RigJoint &joint : joints) {
        if (m_content->rig.setJoint(joint))
            ids.push_back(joint.id);
    }
    emitChanged(parts, std::move(ids));
}

void Document::setWeights(std::span<const int> vertices, std::span<const SkinInfluences> weights)
{
    auto target = meshprops::weights(m_content->mesh);
    const size_t n = std::min(vertices.size(), weights.size());
    for (size_t i = 0; i < n; ++i) {
        const int v = vertices[i];
        if (v >= 0 && static_cast<size_t>(v) < target.size())
            target[v] = weights[i];
    }
    syncDuplicateWeights();
    emitChanged(ChangeEvent::Weights, {}, std::vector<int>(vertices.begin(), vertices.begin() + n));
}

void Document::setAllWeights(std::span<const SkinInfluences> weights)
{
    auto target = meshprops::weights(m_content->mesh);
    std::copy_n(weights.begin(), std::min(weights.size(), target.size()), target.begin());
    syncDuplicateWeights();
    emitChanged(ChangeEvent::Weights);
}

void Document::syncDuplicateWeights()
{
    // Vertices past the source count are corner copies of faces OpenMesh could not share; they
    // must always carry their source vertex's weights.
    const Mesh &mesh = m_content->mesh;
    const int sources = meshprops::sourceVertexCount(mesh);
    if (sources >= static_cast<int>(mesh.n_vertices()))
        return;
    auto weights = meshprops::weights(m_content->mesh);
    auto source = meshprops::sourceVertex(m_content->mesh);
    for (size_t v = sources; v < weights.size(); ++v) {
        const int s = source[v];
        if (s >= 0 && s < sources)
            weights[v] = weights[s];
    }
}

void Document::setAnimation(const Animation &animation)
{
    m_content->animation = animation;
    emitChanged(ChangeEvent::Metadata);
}

void Document::insertReferenceImage(int index, const ReferenceImage &image)
{
    auto &images = m_content->referenceImages;
    index = std::clamp(index, 0, static_cast<int>(images.size()));
    images.insert(images.begin() + index, image);
    m_nextReferenceImageId = std::max(m_nextReferenceImageId, image.id + 1);
    emitChanged(ChangeEvent::ReferenceImages);
}

void Document::removeReferenceImage(std::uint32_t id)
{
    auto &images = m_content->referenceImages;
    std::erase_if(images, [id](const ReferenceImage &image) { return image.id == id; });
    emitChanged(ChangeEvent::ReferenceImages);
}

void Document::setReferenceImage(const ReferenceImage &image)
{
    for (ReferenceImage &existing : m_content->referenceImages) {
        if (existing.id == image.id) {
            existing = image;
            emitChanged(ChangeEvent::ReferenceImages);
            return;
        }
    }
}

std::uint32_t Document::allocateReferenceImageId()
{
    return m_nextReferenceImageId++;
}

void Document::setHanimInfo(const QString &templateName, bool inHanimFrame, double unitsPerMetre)
{
    m_content->hanimTemplate = templateName;
    m_content->inHanimFrame = inHanimFrame;
    m_content->unitsPerMetre = unitsPerMetre;
    emitChanged(ChangeEvent::Metadata);
}

void Document::setMs3dModelInfo(const Ms3dModelInfo &info)
{
    m_content->ms3d = info;
    emitChanged(ChangeEvent::Metadata);
}

void Document::emitChanged(ChangeEvent::Parts parts, std::vector<JointId> joints,
                           std::vector<int> vertices)
{
    ChangeEvent event;
    event.parts = parts;
    event.joints = std::move(joints);
    event.vertices = std::move(vertices);
    Q_EMIT changed(event);
}

} // namespace marionette
