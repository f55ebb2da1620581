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
    Dump &s(const QString &v)
    {
        m_stream << v;
        return *this;
    }
    Dump &b(const QByteArray &v)
    {
        m_stream << v;
        return *this;
    }
    template <typename Vec>
    Dump &vec(const Vec &v, int n)
    {
        for (int k = 0; k < n; ++k)
            d(static_cast<double>(v[k]));
        return *this;
    }
    Dump &tag(const char *name)
    {
        m_stream << QByteArray(name);
        return *this;
    }

private:
    QDataStream m_stream;
};

void dumpMesh(Dump &out, const Mesh &mesh)
{
    out.tag("mesh").i(mesh.n_vertices()).i(mesh.n_faces()).i(meshprops::sourceVertexCount(mesh));
    for (auto v : mesh.vertices())
        out.vec(mesh.point(v), 3).vec(mesh.normal(v), 3);
    for (auto f : mesh.faces()) {
        out.vec(mesh.normal(f), 3);
        for (auto h : mesh.fh_range(f))
            out.i(mesh.to_vertex_handle(h).idx()).vec(mesh.normal(h), 3).vec(mesh.texcoord2D(h), 2);
    }
    out.tag("weights");
    for (const SkinInfluences &w : meshprops::weights(mesh)) {
        for (int k = 0; k < SkinInfluences::kMaxInfluences; ++k)
            out.i(w.joints[k].value).f(w.weights[k]);
    }
    out.tag("source");
    for (int s : meshprops::sourceVertex(mesh))
        out.i(s);
    out.tag("vflags");
    for (auto x : meshprops::vertexFlags(mesh))
        out.i(x);
    out.tag("fgroup");
    for (auto x : meshprops::faceGroup(mesh))
        out.i(x);
    out.tag("fflags");
    for (auto x : meshprops::faceFlags(mesh))
        out.i(x);
    out.tag("smoothing");
    for (auto x : meshprops::smoothingGroup(mesh))
        out.i(x);
}

void dumpJoint(Dump &out, const RigJoint &j)
{
    out.tag("joint").i(j.id.value).i(j.parent.value).s(j.name).s(j.hanimName).s(j.comment);
    out.vec(j.offset, 3).vec(j.restRotation, 3).i(static_cast<int>(j.type)).vec(j.axis, 3);
    for (const AxisLimit &a : j.limits.axis)
        out.d(a.min).d(a.max);
    out.vec(j.pose, 3).f(j.color[0]).f(j.color[1]).f(j.color[2]).i(j.hasColor).i(j.ms3dFlags);
    out.s(j.unresolvedParentName);
}

} // namespace

QByteArray Document::fingerprint() const
{
    QByteArray bytes;
    Dump out(&bytes);
    const DocumentContent &c = m_content;
    dumpMesh(out, c.mesh);
    out.tag("groups").i(static_cast<qint64>(c.groups.size()));
    for (const MeshGroup &g : c.groups) {
        out.s(g.name).i(g.flags).i(g.materialIndex).s(g.comment).i(static_cast<qint64>(g.triangleOrder.size()));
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
    std::vector<JointId> keyed = std::vector<JointId>(c.animation.keys.keyBegin(), c.animation.keys.keyEnd());
    std::sort(keyed.begin(), keyed.end());
    for (JointId id : keyed) {
        const JointKeys &k = c.animation.keys.value(id);
        out.i(id.value).i(static_cast<qint64>(k.rotation.size())).i(static_cast<qint64>(k.translation.size()));
        for (const auto *channel : {&k.rotation, &k.translation})
            for (const AnimationKey &key : *channel)
                out.f(key.time).f(key.value[0]).f(key.value[1]).f(key.value[2]);
    }
    out.tag("images").i(static_cast<qint64>(c.referenceImages.size()));
    for (const ReferenceImage &r : c.referenceImages) {
        out.i(r.id).i(static_cast<int>(r.view)).s(r.name).b(r.bytes).d(r.centre.x()).d(r.centre.y());
        out.d(r.width).d(r.opacity).i(r.visible).i(r.locked);
    }
    const Ms3dModelInfo &m = c.ms3d;
    out.tag("ms3d").i(m.version).i(m.hasModelExtra).f(m.jointSize).i(m.transparencyMode).f(m.alphaRef);
    out.s(m.modelComment).i(m.hasModelComment).i(m.vertexExtraSubVersion);
    out.tag("hanim").s(c.hanimTemplate).i(c.inHanimFrame).d(c.unitsPerMetre);
    return bytes;
}

} // namespace marionette
