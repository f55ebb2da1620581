// Document::fingerprint(): a canonical dump of the whole content, used by tests to prove that
// undo/redo and save/load round trips restore a document exactly.
#include "document.h"

#include "meshproperties.h"

#include <QDataStream>
#include <QIODevice>

#include <algorithm>
#include <bit>

namespace marionette {
namespace {

class Dump
{
public:
    explicit Dump(QByteArray *bytes) : m_stream(bytes, QIODevice::WriteOnly)
    {
        m_stream.setVersion(QDataStream::Qt_6_4);
    }
    Dump &f(float v)
    {
        m_stream << std::bit_cast<quint32>(v);
        return *this;
    }
    Dump &d(double v)
    {
        m_stream << std::bit_cast<quint64>(v);
        return *this;
    }
    Dump &i(qint64 v)
    {
        m_stream << v;
        return *this;
    }
    // Length + contents, so that a null and an empty string (or byte array) compare equal.
    Dump &s(const QString &v) { return b(v.toUtf8()); }
    Dump &b(const QByteArray &v)
    {
        m_stream << quint64(v.size());
        m_stream.writeRawData(v.constData(), static_cast<int>(v.size()));
        return *this;
    }
    template <typename Vec> Dump &vec(const Vec &v, int n)
    {
        for (int k = 0; k < n; ++k)
            d(static_cast<double>(v[k]));
        return *this;
    }
    Dump &tag(const char *name) { return b(QByteArray(name)); }

private:
    QDataStream m_stream;
};

void dumpMesh(Dump &out, const Mesh &mesh)
{
    out.tag("mesh").i(mesh.n_vertices()).i(mesh.n_faces()).i(meshprops::sourceVertexCount(mesh));
    // Vertex and face normals are derived from the corners (no file stores them as such), so they
    // are left out: the per-corner normals below are the data.
    for (auto v : mesh.vertices())
        out.vec(mesh.point(v), 3);
    for (auto f : mesh.faces()) {
        for (auto h : mesh.fh_range(f))
            out.i(mesh.to_vertex_handle(h).idx()).vec(mesh.normal(h), 3).vec(mesh.texcoord2D(h), 2);
    }
    out.tag("weights");
    // A mesh without the weights property is all unskinned: dump it as such, so that a command
    // which creates the property (setting one vertex) and undoes it compares equal.
    const std::span<const SkinInfluences> weights = meshprops::weights(mesh);
    for (size_t v = 0; v < mesh.n_vertices(); ++v) {
        const SkinInfluences w = v < weights.size() ? weights[v] : SkinInfluences{};
        for (int k = 0; k < SkinInfluences::kMaxInfluences; ++k)
            out.i(w.joints[k].value).f(w.weights[k]);
    }
    // A missing property reads as its default, so "never set" equals "set to the default".
    auto dumpProperty = [&out](const char *tag, auto values, size_t count, qint64 missing,
                               bool identity = false) {
        out.tag(tag);
        for (size_t k = 0; k < count; ++k)
            out.i(k < values.size() ? qint64(values[k]) : (identity ? qint64(k) : missing));
    };
    dumpProperty("source", meshprops::sourceVertex(mesh), mesh.n_vertices(), 0, true);
    dumpProperty("vflags", meshprops::vertexFlags(mesh), mesh.n_vertices(), 0);
    dumpProperty("fgroup", meshprops::faceGroup(mesh), mesh.n_faces(), 0);
    dumpProperty("fflags", meshprops::faceFlags(mesh), mesh.n_faces(), 0);
    dumpProperty("smoothing", meshprops::smoothingGroup(mesh), mesh.n_faces(), 1);
}

void dumpJoint(Dump &out, const RigJoint &j)
{
    out.tag("joint").i(j.id.value).i(j.parent.value).s(j.name).s(j.hanimName).s(j.comment);
    out.vec(j.offset, 3).vec(j.restRotation, 3).i(static_cast<int>(j.type)).vec(j.axis, 3);
    const DofLimits &l = j.limits;
    out.i(static_cast<int>(l.mode));
    for (int k = 0; k < 3; ++k)
        out.d(l.axis[k].min).d(l.axis[k].max).i(l.locked[k]);
    const SwingTwistLimit &st = l.swingTwist;
    out.vec(st.twistAxis, 3).vec(st.swingAxis, 3).d(st.twist.min).d(st.twist.max);
    for (double h : st.swing)
        out.d(h);
    out.i(st.twistLocked).i(st.swingLocked);
    out.vec(j.pose, 3).f(j.color[0]).f(j.color[1]).f(j.color[2]).i(j.hasColor).i(j.ms3dFlags);
    out.s(j.unresolvedParentName);
}

} // namespace

QByteArray Document::fingerprint(const DocumentContent &c)
{
    QByteArray bytes;
    Dump out(&bytes);
    dumpMesh(out, c.mesh);
    out.tag("groups").i(static_cast<qint64>(c.groups.size()));
    for (const MeshGroup &g : c.groups) {
        out.s(g.name)
            .i(g.flags)
            .i(g.materialIndex)
            .s(g.comment)
            .i(static_cast<qint64>(g.triangleOrder.size()));
        for (int t : g.triangleOrder)
            out.i(t);
    }
    out.tag("materials").i(static_cast<qint64>(c.materials.size()));
    for (const Material &m : c.materials) {
        out.s(m.name);
        for (const auto *colour : {&m.ambient, &m.diffuse, &m.specular, &m.emissive})
            for (float x : *colour)
                out.f(x);
        out.f(m.shininess).f(m.transparency).i(m.mode).s(m.texture).s(m.alphaMap).s(m.comment);
    }
    out.tag("rig").i(c.rig.jointCount());
    for (const RigJoint &j : c.rig.joints())
        dumpJoint(out, j);
    out.tag("animation").f(c.animation.fps).f(c.animation.currentTime).i(c.animation.totalFrames);
    std::vector<JointId> keyed =
        std::vector<JointId>(c.animation.keys.keyBegin(), c.animation.keys.keyEnd());
    std::sort(keyed.begin(), keyed.end());
    for (JointId id : keyed) {
        const JointKeys &k = c.animation.keys.value(id);
        out.i(id.value)
            .i(static_cast<qint64>(k.rotation.size()))
            .i(static_cast<qint64>(k.translation.size()));
        for (const auto *channel : {&k.rotation, &k.translation})
            for (const AnimationKey &key : *channel)
                out.f(key.time).f(key.value[0]).f(key.value[1]).f(key.value[2]);
    }
    out.tag("poses").i(static_cast<qint64>(c.animation.namedPoses.size()));
    for (const NamedPose &p : c.animation.namedPoses)
        out.s(p.name).i(p.frame);
    out.tag("images").i(static_cast<qint64>(c.referenceImages.size()));
    for (const ReferenceImage &r : c.referenceImages) {
        out.i(r.id)
            .i(static_cast<int>(r.view))
            .s(r.name)
            .b(r.bytes)
            .d(r.centre.x())
            .d(r.centre.y());
        out.d(r.width).d(r.opacity).i(r.visible).i(r.locked);
    }
    const Ms3dModelInfo &m = c.ms3d;
    // version and vertexExtraSubVersion describe the file it came from, not the content.
    out.tag("ms3d").f(m.jointSize).i(m.transparencyMode).f(m.alphaRef);
    out.s(m.modelComment).i(m.hasModelComment);
    out.tag("hanim").s(c.hanimTemplate).i(c.inHanimFrame).d(c.unitsPerMetre);
    return bytes;
}

} // namespace marionette
