#include "weightbrushstroke.h"

#include "brushmath.h"
#include "influenceedit.h"
#include "mirrorvertexmap.h"
#include "vertexneighbours.h"

#include "model/commands/jointmirror.h"
#include "model/commands/setweightscommand.h"
#include "model/documentcontent.h"
#include "model/meshproperties.h"
#include "model/rig.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace marionette {
namespace {

bool allFinite(std::span<const float> values)
{
    return std::all_of(values.begin(), values.end(), [](float v) { return std::isfinite(v); });
}

bool fail(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return false;
}

// True when the joint's name (or H-Anim name) says which side it is on.
bool isSided(const RigJoint &joint)
{
    return !mirroredSideName(joint.hanimName).isEmpty() || !mirroredSideName(joint.name).isEmpty();
}

} // namespace

WeightBrushStroke::WeightBrushStroke() = default;
WeightBrushStroke::~WeightBrushStroke() = default;

bool WeightBrushStroke::begin(const DocumentContent &content, std::span<const float> positions,
                              std::span<const float> normals, JointId joint,
                              const WeightBrushSettings &settings, QString *error)
{
    WeightStrokeTarget target;
    target.mesh = &content.mesh;
    target.rig = &content.rig;
    target.positions = positions;
    target.normals = normals;
    return begin(target, joint, settings, error);
}

bool WeightBrushStroke::begin(const WeightStrokeTarget &target, JointId joint,
                              const WeightBrushSettings &settings, QString *error)
{
    end();
    m_neighbours.reset();
    m_mirror.reset();
    if (!target.mesh || !target.rig || target.mesh->n_vertices() == 0)
        return fail(error,
                    QCoreApplication::translate("WeightBrush", "There is no mesh to paint."));
    const Mesh &mesh = *target.mesh;
    const Rig &rig = *target.rig;
    const RigJoint *painted = rig.joint(joint);
    if (!painted)
        return fail(error, QCoreApplication::translate("WeightBrush",
                                                       "The joint to paint does not exist."));
    const QString problem = settings.validate();
    if (!problem.isEmpty())
        return fail(error, problem);
    if (settings.lockedJoints.contains(joint))
        return fail(error, QCoreApplication::translate("WeightBrush",
                                                       "Joint %1 is locked: unlock it to paint it.")
                               .arg(painted->name));
    const int sources = std::min<int>(meshprops::sourceVertexCount(mesh), int(mesh.n_vertices()));
    const size_t floats = 3 * size_t(sources);
    std::vector<float> rest;
    std::span<const float> positions = target.positions;
    if (positions.empty()) {
        rest.resize(floats);
        for (int v = 0; v < sources; ++v) {
            const OpenMesh::Vec3f p = mesh.point(OpenMesh::VertexHandle(v));
            std::copy(p.data(), p.data() + 3, rest.begin() + 3 * size_t(v));
        }
        positions = rest;
    }
    if (positions.size() < floats)
        return fail(error, QCoreApplication::translate(
                               "WeightBrush",
                               "The brush needs one position per vertex (%1 for %2 vertices).")
                               .arg(positions.size() / 3)
                               .arg(sources));
    positions = positions.first(floats);
    if (!allFinite(positions))
        return fail(error, QCoreApplication::translate("WeightBrush",
                                                       "Some vertex positions are not numbers."));
    if (settings.frontFacesOnly &&
        (target.normals.size() < floats || !allFinite(target.normals.first(floats))))
        return fail(error,
                    QCoreApplication::translate(
                        "WeightBrush", "Painting front faces only needs the vertex normals."));

    m_mirrorJoint = {};
    if (settings.xMirror) {
        const JointId partner = mirrorPartner(rig, joint);
        m_mirrorJoint = partner.isValid() ? partner : isSided(*painted) ? JointId{} : joint;
        if (m_mirrorJoint.isValid() && m_mirrorJoint != joint &&
            settings.lockedJoints.contains(m_mirrorJoint))
            return fail(error, QCoreApplication::translate(
                                   "WeightBrush", "The mirror joint %1 is locked: unlock it to "
                                                  "paint with X-mirror.")
                                   .arg(rig.joint(m_mirrorJoint)->name));
    }

    m_neighbours = target.neighbours && target.neighbours->vertexCount() == sources
                       ? target.neighbours
                       : nullptr;
    m_mirror = target.mirror && target.mirror->vertexCount() == sources ? target.mirror : nullptr;
    const bool needNeighbours = settings.mode == BrushMode::Blur || (settings.xMirror && !m_mirror);
    if (needNeighbours && !m_neighbours)
        m_neighbours = std::make_shared<const VertexNeighbours>(VertexNeighbours::build(mesh));
    if (settings.xMirror && !m_mirror)
        m_mirror = std::make_shared<const MirrorVertexMap>(
            MirrorVertexMap::build(mesh, m_neighbours.get()));

    m_settings = settings;
    m_joint = joint;
    m_joints = JointTable(rig, settings.lockedJoints);
    const std::span<const SkinInfluences> weights = meshprops::weights(mesh);
    m_weights.assign(sources, SkinInfluences{});
    std::copy_n(weights.begin(), std::min<size_t>(weights.size(), sources), m_weights.begin());
    m_tree.build(positions);
    m_normals.clear();
    if (settings.frontFacesOnly)
        m_normals.assign(target.normals.begin(), target.normals.begin() + floats);
    m_touchedOf.assign(sources, -1);
    m_opOf.assign(sources, -1);
    m_moveSlot.assign(sources, -1);
    m_touched.clear();
    m_lastDab.reset();
    m_dabCount = 0;
    m_active = true;
    return true;
}

void WeightBrushStroke::end()
{
    m_active = false;
    m_touched.clear();
    m_touched.shrink_to_fit();
    m_weights = {};
    m_touchedOf = {};
    m_opOf = {};
    m_moveSlot = {};
    m_normals = {};
    m_tree = VertexKdTree();
    m_lastDab.reset();
    m_dabEdit.clear();
    m_moveEdit.clear();
    m_dabCount = 0;
}

WeightBrushStroke::Touched &WeightBrushStroke::touch(int vertex)
{
    int &index = m_touchedOf[vertex];
    if (index < 0) {
        index = int(m_touched.size());
        m_touched.push_back(Touched{vertex, m_weights[vertex], {0.0f, 0.0f}});
    }
    return m_touched[index];
}

const SkinInfluences &WeightBrushStroke::startWeights(int vertex) const
{
    const int index = m_touchedOf[vertex];
    return index >= 0 ? m_touched[index].start : m_weights[vertex];
}

MirrorRole WeightBrushStroke::mirrorRole(int vertex) const
{
    return m_mirror && m_mirrorJoint.isValid() ? m_mirror->roleOf(vertex) : MirrorRole::None;
}

float WeightBrushStroke::blurTarget(int vertex, JointId joint) const
{
    // Blender's blur: the average over the corners of the faces around the vertex, of the
    // stroke-start weights (one coat) or the current ones (accumulate).
    auto reference = [&](int v) -> const SkinInfluences & {
        return m_settings.accumulate ? m_weights[v] : startWeights(v);
    };
    const int faces = m_neighbours->faceCount(vertex);
    double sum = double(faces) * reference(vertex).weightOf(joint);
    double count = faces;
    const auto neighbours = m_neighbours->neighbours(vertex);
    const auto edgeFaces = m_neighbours->edgeFaces(vertex);
    for (size_t i = 0; i < neighbours.size(); ++i) {
        sum += double(edgeFaces[i]) * reference(neighbours[i]).weightOf(joint);
        count += edgeFaces[i];
    }
    return count > 0.0 ? float(sum / count) : reference(vertex).weightOf(joint);
}

void WeightBrushStroke::addOp(int vertex, int channel, float alpha)
{
    int &index = m_opOf[vertex];
    if (index < 0) {
        index = int(m_ops.size());
        m_ops.push_back(Op{vertex, {0.0f, 0.0f}, {0.0f, 0.0f}});
    }
    float &a = m_ops[index].alpha[channel];
    a = std::max(a, alpha);
}

void WeightBrushStroke::applyOp(const Op &op)
{
    const int v = op.vertex;
    Touched &touched = touch(v);
    const SkinInfluences &current = m_weights[v];
    PinnedWeight pinned[2];
    int count = 0;
    for (int channel = 0; channel < 2; ++channel) {
        const float alpha = op.alpha[channel];
        if (!(alpha > 0.0f))
            continue;
        if (!m_settings.accumulate) {
            // One coat: only a stronger dab than any before repaints, from the start weight.
            if (alpha <= touched.maxAlpha[channel])
                continue;
            touched.maxAlpha[channel] = alpha;
        }
        const JointId joint = channel == 0 ? m_joint : m_mirrorJoint;
        const float now = current.weightOf(joint);
        const float from = m_settings.accumulate ? now : touched.start.weightOf(joint);
        const float target =
            m_settings.mode == BrushMode::Blur ? op.blurTarget[channel] : float(m_settings.weight);
        float painted = blendWeight(m_settings.mode, from, target, alpha, m_settings.invert);
        if (!m_settings.accumulate)
            painted = clampMonotonic(from, now, painted);
        pinned[count++] = PinnedWeight{joint, painted};
    }
    if (count == 0)
        return;
    if (count == 2 && m_mirror && m_mirror->isCentre(v)) {
        // A centre vertex gets both sides' joints, balanced (Blender's x-mirror rule).
        const float balanced = 0.5f * (pinned[0].weight + pinned[1].weight);
        pinned[0].weight = pinned[1].weight = balanced;
    }
    SkinInfluences next = current;
    if (!setJointWeights(next, std::span<const PinnedWeight>(pinned, count), m_joints,
                         m_settings.autoNormalize, mirrorRole(v)) ||
        next == current)
        return;
    m_weights[v] = next;
    m_dabEdit.add(v, next);
}

const WeightEdit &WeightBrushStroke::dab(const Eigen::Vector3d &centre,
                                         const Eigen::Vector3d &viewDirection)
{
    m_dabEdit.clear();
    if (!m_active || !centre.allFinite())
        return m_dabEdit;
    Eigen::Vector3f view = Eigen::Vector3f::Zero();
    if (m_settings.frontFacesOnly) {
        if (!viewDirection.allFinite() || !(viewDirection.norm() > 0.0))
            return m_dabEdit;
        view = viewDirection.normalized().cast<float>();
    }
    const double radius = m_settings.radius;
    // Unsorted: every vertex is painted on its own (the order only matters for blur, whose
    // averages are all taken before any vertex changes).
    m_tree.withinRadius(centre, radius, m_hits, false);
    m_ops.clear();
    const bool mirrored = m_mirror && m_mirrorJoint.isValid();
    const int mirrorChannel = m_mirrorJoint == m_joint ? 0 : 1;
    for (const auto &[v, distance] : m_hits) {
        if (m_settings.frontFacesOnly) {
            const Eigen::Map<const Eigen::Vector3f> normal(&m_normals[3 * size_t(v)]);
            if (!(normal.dot(view) < 0.0f))
                continue; // facing away (or edge-on)
        }
        const float alpha =
            float(m_settings.strength * brushFalloff(m_settings.falloff, distance, radius));
        if (!(alpha > 0.0f))
            continue;
        addOp(v, 0, alpha);
        if (mirrored) {
            const int partner = m_mirror->mirrorOf(v);
            if (partner >= 0)
                addOp(partner, mirrorChannel, alpha);
        }
    }
    if (m_settings.mode == BrushMode::Blur) {
        // Every average is taken before any vertex of this dab changes (as Blender's per-dab
        // precomputed weights), so the result does not depend on the order of the vertices.
        for (Op &op : m_ops)
            for (int channel = 0; channel < 2; ++channel)
                if (op.alpha[channel] > 0.0f)
                    op.blurTarget[channel] =
                        blurTarget(op.vertex, channel == 0 ? m_joint : m_mirrorJoint);
    }
    for (const Op &op : m_ops) {
        applyOp(op);
        m_opOf[op.vertex] = -1;
    }
    ++m_dabCount;
    m_lastDab = centre;
    return m_dabEdit;
}

const WeightEdit &WeightBrushStroke::dabTo(const Eigen::Vector3d &cursor,
                                           const Eigen::Vector3d &viewDirection)
{
    m_moveEdit.clear();
    if (!m_active || !cursor.allFinite())
        return m_moveEdit;
    auto merge = [&](const WeightEdit &edit) {
        for (int i = 0; i < edit.size(); ++i) {
            int &slot = m_moveSlot[edit.vertices[i]];
            if (slot >= 0) {
                m_moveEdit.weights[slot] = edit.weights[i];
            } else {
                slot = m_moveEdit.size();
                m_moveEdit.add(edit.vertices[i], edit.weights[i]);
            }
        }
    };
    if (!m_lastDab) {
        merge(dab(cursor, viewDirection));
    } else {
        for (const Eigen::Vector3d &centre :
             spacedDabCentres(*m_lastDab, cursor, m_settings.dabDistance()))
            merge(dab(centre, viewDirection));
    }
    for (const int v : m_moveEdit.vertices)
        m_moveSlot[v] = -1;
    return m_moveEdit;
}

WeightEdit WeightBrushStroke::result() const
{
    std::vector<const Touched *> touched;
    touched.reserve(m_touched.size());
    for (const Touched &t : m_touched)
        touched.push_back(&t);
    std::sort(touched.begin(), touched.end(),
              [](const Touched *a, const Touched *b) { return a->vertex < b->vertex; });
    WeightEdit edit;
    for (const Touched *t : touched) {
        const SkinInfluences &now = m_weights[t->vertex];
        if (now == t->start)
            continue;
        const SkinInfluences stored = quantisedKeepingLocks(now, m_joints, mirrorRole(t->vertex));
        if (stored != t->start)
            edit.add(t->vertex, stored);
    }
    return edit;
}

WeightEdit WeightBrushStroke::revert() const
{
    WeightEdit edit;
    for (const Touched &t : m_touched)
        if (m_weights[t.vertex] != t.start)
            edit.add(t.vertex, t.start);
    // Ascending, as result() (the order SetWeightsCommand and Document::setWeights expect).
    std::vector<int> order(edit.size());
    for (int i = 0; i < edit.size(); ++i)
        order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return edit.vertices[a] < edit.vertices[b]; });
    WeightEdit sorted;
    for (const int i : order)
        sorted.add(edit.vertices[i], edit.weights[i]);
    return sorted;
}

std::unique_ptr<SetWeightsCommand> WeightBrushStroke::makeCommand(Document *document) const
{
    return makeSetWeightsCommand(document, result(),
                                 QCoreApplication::translate("UndoCommands", "Paint weights"));
}

} // namespace marionette
