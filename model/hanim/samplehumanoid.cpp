#include "samplehumanoid.h"

#include "hanimnames.h"
#include "hanimtemplate.h"

#include "model/meshbuilder.h"
#include "model/meshproperties.h"

#include <Eigen/Geometry>
#include <QHash>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>

// The mannequin is generated here rather than loaded from a file: it must follow the template's
// joint centres exactly (tests and the editor's first screen rely on it), stay free of licence
// questions, and cost nothing to ship. Every part is a closed UV-sphere-like shell (rings between
// two poles), so every edge has two faces; parts overlap like the pieces of a wooden mannequin.

namespace marionette {

namespace {

using Eigen::Vector3d;

/// sign(x)·|x|^e, the superellipse power.
double spow(double x, double e)
{
    return std::copysign(std::pow(std::abs(x), e), x);
}

/// Right-handed orthonormal frame (u, v, w) with w along `axis`.
struct Frame
{
    Vector3d u, v, w;

    static Frame along(const Vector3d &axis, const Vector3d &hint = Vector3d::UnitX())
    {
        Frame f;
        f.w = axis.normalized();
        Vector3d h = hint - hint.dot(f.w) * f.w;
        if (h.norm() < 1e-6)
            h = Vector3d::UnitY() - Vector3d::UnitY().dot(f.w) * f.w;
        f.u = h.normalized();
        f.v = f.w.cross(f.u);
        return f;
    }
};

/// How a part's vertices are weighted: `joint` (the segment's joint), blended towards `parent`
/// around `start` and towards `child` around `end` along the part's bone axis.
struct Skin
{
    QString joint;
    QString parent; // empty: no blend at the start
    QString child;  // empty: no blend at the end
    Vector3d start = Vector3d::Zero();
    Vector3d end = Vector3d::Zero();
    double blend = 0.05; // half-width of each blend zone (metres along the bone)
};

/// A part weighted entirely to one joint.
Skin onJoint(const QString &joint)
{
    Skin s;
    s.joint = joint;
    return s;
}

double smoothstep(double t)
{
    t = std::clamp(t, 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

class Generator
{
public:
    Generator(const Rig &rig, const SampleHumanoidOptions &options)
        : m_rig(rig), m_symmetric(options.symmetric), m_detail(options.detail)
    {}

    /// Ring and segment counts scaled by the detail option (segments stay even, which the
    /// symmetric triangulation of midline parts needs).
    int rings(int base) const
    {
        return m_detail == 1.0 ? base : std::max(4, int(std::lround(base * m_detail)));
    }
    int segments(int base) const
    {
        return m_detail == 1.0 ? base : std::max(8, 2 * int(std::lround(base * m_detail / 2)));
    }

    /// Adds a closed shell: `rings` + 1 latitude rows (row 0 and `rings` are the poles) of
    /// `segments` vertices; pos(row, column) is a point, φ grows anticlockwise about the shell's
    /// w axis and rows go from the −w pole to the +w pole, which winds the faces outwards.
    /// `midline`: the shell is centred on x = 0 with its u axis along X; in a symmetric figure its
    /// vertices and triangles are then made exact mirror images of each other across x = 0.
    void addShell(int rings, int segments, const std::function<Vector3d(int, int)> &pos,
                  const Skin &skin, bool midline = false)
    {
        // Resolve the joint names once per part, not per vertex.
        m_ids = {id(skin.joint), skin.parent.isEmpty() ? JointId{} : id(skin.parent),
                 skin.child.isEmpty() ? JointId{} : id(skin.child)};
        const bool mirrored = m_symmetric && midline;
        const auto snap = [&](Vector3d p) {
            if (mirrored)
                p.x() = 0.0;
            return p;
        };
        const int poleA = vertex(snap(pos(0, 0)), skin);
        std::vector<int> previous;
        std::vector<Vector3d> points(segments);
        for (int i = 1; i < rings; ++i) {
            for (int j = 0; j < segments; ++j)
                points[j] = pos(i, j);
            if (mirrored) {
                // The mirror across x = 0 takes column j (angle φ) to column n/2 − j (π − φ).
                for (int j = 0; j < segments; ++j) {
                    const int m = (segments / 2 - j + segments) % segments;
                    if (m == j)
                        points[j].x() = 0.0;
                    else if (j < m)
                        points[m] = Vector3d(-points[j].x(), points[j].y(), points[j].z());
                }
            }
            std::vector<int> row(segments);
            for (int j = 0; j < segments; ++j)
                row[j] = vertex(points[j], skin);
            if (i == 1) {
                for (int j = 0; j < segments; ++j)
                    triangle(poleA, row[(j + 1) % segments], row[j]);
            } else {
                for (int j = 0; j < segments; ++j) {
                    const int k = (j + 1) % segments;
                    // Mirrored quads need mirrored diagonals: one way where the quad lies on
                    // the +X side, the other way on the −X side.
                    const bool otherDiagonal =
                        mirrored && std::cos(2.0 * std::numbers::pi * (j + 0.5) / segments) < 0.0;
                    if (otherDiagonal) {
                        triangle(previous[j], previous[k], row[j]);
                        triangle(previous[k], row[k], row[j]);
                    } else {
                        triangle(previous[j], previous[k], row[k]);
                        triangle(previous[j], row[k], row[j]);
                    }
                }
            }
            previous = std::move(row);
        }
        const int poleB = vertex(snap(pos(rings, 0)), skin);
        for (int j = 0; j < segments; ++j)
            triangle(previous[j], previous[(j + 1) % segments], poleB);
    }

    /// Superellipsoid centred at `c` with semi-axes (a, b, c) along (u, v, w); e1 shapes the
    /// meridians, e2 the parallels (1 = ellipsoid, < 1 boxier).
    void addSuperellipsoid(const Vector3d &centre, const Frame &f, const Vector3d &semi, double e1,
                           double e2, int rings, int segments, const Skin &skin,
                           bool midline = false)
    {
        rings = this->rings(rings);
        segments = this->segments(segments);
        addShell(
            rings, segments,
            [&](int i, int j) {
                const double eta = -std::numbers::pi / 2 + std::numbers::pi * i / rings;
                const double phi = 2.0 * std::numbers::pi * j / segments;
                const double r = spow(std::cos(eta), e1);
                const double h =
                    (i == 0 || i == rings) ? (i == 0 ? -1.0 : 1.0) : spow(std::sin(eta), e1);
                const double pu = (i == 0 || i == rings) ? 0.0 : r * spow(std::cos(phi), e2);
                const double pv = (i == 0 || i == rings) ? 0.0 : r * spow(std::sin(phi), e2);
                return Vector3d(centre + semi.x() * pu * f.u + semi.y() * pv * f.v +
                                semi.z() * h * f.w);
            },
            skin, midline);
    }

    /// Tapered capsule: spheres of radius r0 at a and r1 at b joined by their tangent cone.
    void addCapsule(const Vector3d &a, const Vector3d &b, double r0, double r1, int rings,
                    int segments, const Skin &skin, const Vector3d &hint = Vector3d::UnitX(),
                    bool midline = false)
    {
        rings = this->rings(rings);
        segments = this->segments(segments);
        const Vector3d d = b - a;
        const double length = d.norm();
        const Frame f = Frame::along(length > 1e-9 ? d : Vector3d::UnitY(), hint);
        // Meridian (h along w, ρ radial): cap at a from β = −π/2 to the tangent angle, the cone's
        // line, then the cap at b up to π/2. Rows are spread evenly by arc length.
        const double beta = length > std::abs(r0 - r1) ? std::asin((r0 - r1) / length) : 0.0;
        const double capA = r0 * (beta + std::numbers::pi / 2);
        const double line = std::sqrt(std::max(0.0, length * length - (r0 - r1) * (r0 - r1)));
        const double capB = r1 * (std::numbers::pi / 2 - beta);
        const double total = capA + line + capB;
        std::vector<std::pair<double, double>> profile(rings + 1);
        for (int i = 0; i <= rings; ++i) {
            const double s = total * i / rings;
            double h = 0.0;
            double rho = 0.0;
            if (s <= capA) {
                const double angle = -std::numbers::pi / 2 + (r0 > 0 ? s / r0 : 0.0);
                h = r0 * std::sin(angle);
                rho = r0 * std::cos(angle);
            } else if (s <= capA + line) {
                const double t = line > 0 ? (s - capA) / line : 0.0;
                const double h0 = r0 * std::sin(beta), h1 = length + r1 * std::sin(beta);
                const double p0 = r0 * std::cos(beta), p1 = r1 * std::cos(beta);
                h = h0 + t * (h1 - h0);
                rho = p0 + t * (p1 - p0);
            } else {
                const double angle = beta + (r1 > 0 ? (s - capA - line) / r1 : 0.0);
                h = length + r1 * std::sin(std::min(angle, std::numbers::pi / 2));
                rho = r1 * std::cos(std::min(angle, std::numbers::pi / 2));
            }
            if (i == 0 || i == rings)
                rho = 0.0;
            profile[i] = {h, rho};
        }
        addShell(
            rings, segments,
            [&](int i, int j) {
                const double phi = 2.0 * std::numbers::pi * j / segments;
                const auto [h, rho] = profile[i];
                return Vector3d(a + h * f.w + rho * (std::cos(phi) * f.u + std::sin(phi) * f.v));
            },
            skin, midline);
    }

    void addSphere(const Vector3d &c, double r, int rings, int segments, const Skin &skin)
    {
        addSuperellipsoid(c, Frame::along(Vector3d::UnitY()), Vector3d(r, r, r), 1.0, 1.0, rings,
                          segments, skin);
    }

    int vertexCount() const { return int(m_points.size()); }
    int triangleCount() const { return int(m_triangles.size()); }

    /// Appends the mirror image across x = 0 of the vertices from `firstVertex` and the
    /// triangles from `firstTriangle` on (winding reversed, so they still face outwards), with
    /// their weights moved to the mirrored joints (l_ <-> r_).
    void mirror(int firstVertex, int firstTriangle)
    {
        const int lastVertex = vertexCount(), lastTriangle = triangleCount();
        const int shift = lastVertex - firstVertex;
        for (int v = firstVertex; v < lastVertex; ++v) {
            const Vector3d p = m_points[v];
            m_points.emplace_back(-p.x(), p.y(), p.z());
            SkinInfluences w = m_weights[v];
            for (int k = 0; k < w.count(); ++k) {
                const RigJoint *joint = m_rig.joint(w.joints[k]);
                w.joints[k] = m_rig.findByName(hanim::mirrorName(joint->name));
            }
            m_weights.push_back(w);
        }
        for (int t = firstTriangle; t < lastTriangle; ++t) {
            const std::array<int, 3> tri = m_triangles[t];
            m_triangles.push_back({tri[0] + shift, tri[2] + shift, tri[1] + shift});
        }
    }

    DocumentContent finish()
    {
        MeshBuilder builder(vertexCount(), triangleCount());
        for (const Vector3d &p : m_points)
            builder.addVertex(OpenMesh::Vec3f(float(p.x()), float(p.y()), float(p.z())));
        for (const std::array<int, 3> &t : m_triangles)
            builder.addTriangle(t[0], t[1], t[2]);
        DocumentContent content;
        builder.finish(&content.mesh);
        auto weights = meshprops::weights(content.mesh);
        std::copy(m_weights.begin(), m_weights.end(), weights.begin());
        auto groups = meshprops::faceGroup(content.mesh);
        std::fill(groups.begin(), groups.end(), 0);
        return content;
    }

private:
    JointId id(const QString &name) const { return m_rig.findByName(name); }

    void triangle(int a, int b, int c) { m_triangles.push_back({a, b, c}); }

    int vertex(const Vector3d &p, const Skin &skin)
    {
        const int index = vertexCount();
        m_points.push_back(p);
        const Vector3d axis = skin.end - skin.start;
        const double length = axis.norm();
        const double s = length > 1e-9 ? (p - skin.start).dot(axis) / length : 0.0;
        const double w = skin.blend;
        // Cross-fades centred on the joints: half and half exactly at a joint centre, all on one
        // side one blend width away from it.
        const double toParent = skin.parent.isEmpty() ? 0.0 : smoothstep((w - s) / (2 * w));
        const double toChild =
            skin.child.isEmpty() ? 0.0 : smoothstep((s - (length - w)) / (2 * w));
        std::pair<JointId, float> pairs[3] = {
            {m_ids[0], float(std::max(0.0, 1.0 - toParent - toChild))},
            {m_ids[1], float(toParent)},
            {m_ids[2], float(toChild)},
        };
        m_weights.push_back(SkinInfluences::fromPairs(pairs));
        return index;
    }

    const Rig &m_rig;
    bool m_symmetric;
    double m_detail;
    std::array<JointId, 3> m_ids{};
    // Kept as plain arrays until finish(): a symmetric figure mirrors whole limbs, which needs
    // the triangles that were added.
    std::vector<Vector3d> m_points;
    std::vector<std::array<int, 3>> m_triangles;
    std::vector<SkinInfluences> m_weights;
};

/// The template with the options' changes to its centres and sites: mirrored to be symmetric,
/// arms raised about the shoulders.
void prepareTemplate(HanimTemplate *t, const SampleHumanoidOptions &options)
{
    if (options.symmetric) {
        for (HanimTemplateJoint &j : t->joints) {
            if (hanim::isRightSide(j.name)) {
                const int left = t->indexOf(hanim::mirrorName(j.name));
                if (left >= 0)
                    j.center = Vector3d(-t->joints[left].center.x(), t->joints[left].center.y(),
                                        t->joints[left].center.z());
            } else if (!hanim::isLeftSide(j.name)) {
                j.center.x() = 0.0;
            }
        }
        for (HanimTemplateSite &s : t->sites) {
            if (hanim::isRightSide(s.name)) {
                const QString leftName = hanim::mirrorName(s.name);
                for (const HanimTemplateSite &l : t->sites) {
                    if (l.name == leftName)
                        s.position = Vector3d(-l.position.x(), l.position.y(), l.position.z());
                }
            } else if (!hanim::isLeftSide(s.name)) {
                s.position.x() = 0.0;
            }
        }
    }
    if (options.armDegrees == 0.0)
        return;
    for (const QString &side : {QStringLiteral("l_"), QStringLiteral("r_")}) {
        const int shoulder = t->indexOf(side + QLatin1String("shoulder"));
        if (shoulder < 0)
            continue;
        const double sign = side == QLatin1String("l_") ? 1.0 : -1.0;
        const Eigen::Matrix3d turn =
            Eigen::AngleAxisd(sign * options.armDegrees / 180.0 * std::numbers::pi,
                              Vector3d::UnitZ())
                .toRotationMatrix();
        const Vector3d pivot = t->joints[shoulder].center;
        QStringList arm; // the joints below the shoulder
        for (int i = 0; i < int(t->joints.size()); ++i) {
            for (int p = t->joints[i].parentIndex; p >= 0; p = t->joints[p].parentIndex) {
                if (p == shoulder) {
                    arm << t->joints[i].name;
                    t->joints[i].center = pivot + turn * (t->joints[i].center - pivot);
                    break;
                }
            }
        }
        for (HanimTemplateSite &s : t->sites) {
            if (arm.contains(s.joint) || s.name == side + QLatin1String("hand_tip"))
                s.position = pivot + turn * (s.position - pivot);
        }
    }
}

} // namespace

DocumentContent makeSampleHumanoid()
{
    return makeSampleHumanoid(SampleHumanoidOptions{});
}

DocumentContent makeSampleHumanoid(const SampleHumanoidOptions &options)
{
    HanimTemplate loa1;
    if (!HanimTemplate::load(QStringLiteral("loa1"), &loa1, nullptr))
        return {};
    prepareTemplate(&loa1, options);
    const Rig rig = loa1.toRig();
    QHash<QString, Vector3d> c;
    for (const HanimTemplateJoint &j : loa1.joints)
        c.insert(j.name, j.center);
    const auto at = [&c](const QString &name) { return c.value(name, Vector3d::Zero()); };
    QHash<QString, Vector3d> site;
    for (const HanimTemplateSite &s : loa1.sites)
        site.insert(s.name, s.position);

    Generator g(rig, options);
    const Vector3d up = Vector3d::UnitY();
    const double top =
        site.value(QStringLiteral("skull_vertex_tip"), Vector3d(0, loa1.height, 0)).y();

    // Head: an egg whose top is the skull vertex (so the figure is exactly the template's height).
    const Vector3d skull = at(QStringLiteral("skullbase"));
    const Vector3d headSemi(0.078, 0.098, 0.118); // (x, z, y)
    const Vector3d headCentre(skull.x(), top - headSemi.z(), skull.z() - 0.008);
    g.addSuperellipsoid(headCentre, Frame::along(up), headSemi, 0.95, 1.0, 24, 32,
                        onJoint(QStringLiteral("skullbase")), true);

    // Neck: from the top of the chest to the skull base, blended into the head at the top.
    const Vector3d vl5 = at(QStringLiteral("vl5"));
    const Vector3d neckBottom(skull.x(), 1.47, -0.028);
    const Vector3d neckTop(skull.x(), skull.y() + 0.01, skull.z() - 0.02);
    g.addCapsule(neckBottom, neckTop, 0.048, 0.042, 14, 20,
                 Skin{QStringLiteral("vl5"), QString(), QStringLiteral("skullbase"), neckBottom,
                      Vector3d(skull.x(), skull.y(), neckTop.z()), 0.03},
                 Vector3d::UnitX(), true);

    // Chest (the l5 segment carries the whole upper trunk at LOA 1) and abdomen (the lumbar part
    // of the trunk, cross-faded from the root to vl5 around the vl5 joint).
    const Vector3d chestCentre(vl5.x(), 1.34, -0.035);
    g.addSuperellipsoid(chestCentre, Frame::along(up), Vector3d(0.15, 0.108, 0.17), 0.6, 0.8, 24,
                        32, onJoint(QStringLiteral("vl5")), true);
    const Vector3d root = at(QStringLiteral("humanoid_root"));
    const Vector3d abdomenCentre(vl5.x(), 1.045, -0.028);
    g.addSuperellipsoid(abdomenCentre, Frame::along(up), Vector3d(0.125, 0.095, 0.12), 0.9, 0.9, 16,
                        28,
                        Skin{QStringLiteral("humanoid_root"), QString(), QStringLiteral("vl5"),
                             Vector3d(vl5.x(), root.y(), abdomenCentre.z()),
                             Vector3d(vl5.x(), vl5.y(), abdomenCentre.z()), 0.06},
                        true);

    // Pelvis around the sacroiliac joint, the hips and the humanoid root.
    const Vector3d sacro = at(QStringLiteral("sacroiliac"));
    // (The default figure's pelvis sits half a millimetre off the sacroiliac joint.)
    const double pelvisOffset = options.symmetric ? 0.0 : 0.0005;
    g.addSuperellipsoid(Vector3d(sacro.x() + pelvisOffset, 0.905, -0.008), Frame::along(up),
                        Vector3d(0.152, 0.094, 0.115), 0.8, 0.8, 18, 32,
                        onJoint(QStringLiteral("sacroiliac")), true);

    for (const QString &side : {QStringLiteral("l_"), QStringLiteral("r_")}) {
        const int firstVertex = g.vertexCount(), firstTriangle = g.triangleCount();
        const auto j = [&](const char *name) { return at(side + QLatin1String(name)); };
        const auto n = [&](const char *name) { return side + QLatin1String(name); };
        const double sign = side == QLatin1String("l_") ? 1.0 : -1.0;

        // Leg: thigh, knee ball, calf, ankle ball, foot.
        const Vector3d hip = j("hip"), knee = j("knee"), ankle = j("talocrural");
        const Vector3d toe = j("metatarsophalangeal_2");
        g.addCapsule(hip, knee, 0.068, 0.05, 20, 24,
                     Skin{n("hip"), QStringLiteral("sacroiliac"), n("knee"), hip, knee, 0.05});
        g.addSphere(knee, 0.054, 14, 20, Skin{n("knee"), n("hip"), QString(), knee, ankle, 0.054});
        g.addCapsule(knee, ankle, 0.048, 0.032, 20, 24,
                     Skin{n("knee"), n("hip"), n("talocrural"), knee, ankle, 0.05});
        g.addSphere(ankle, 0.038, 12, 18,
                    Skin{n("talocrural"), n("knee"), QString(), ankle, toe, 0.038});
        const Vector3d heel = site.value(n("calcaneus_posterior_pt"), ankle - Vector3d(0, 0, 0.05));
        const Vector3d tip = site.value(n("middistal_tip"), toe + Vector3d(0, 0, 0.1));
        Vector3d length = tip - heel;
        length.y() = 0.0;
        const double footHeight = 0.036;
        const Vector3d footCentre(0.5 * (heel.x() + tip.x()), footHeight,
                                  0.5 * (heel.z() + tip.z()));
        // Flat sole on y = 0: the parallels are rounded rectangles (e2 < 1) in the (side, up)
        // plane, the meridians round the heel and the toes.
        const Frame footFrame = Frame::along(length, Vector3d(sign, 0, 0));
        g.addSuperellipsoid(footCentre, footFrame,
                            Vector3d(0.046, footHeight, 0.5 * length.norm() + 0.006), 0.7, 0.35, 20,
                            28,
                            Skin{n("talocrural"), QString(), n("metatarsophalangeal_2"),
                                 footCentre - (0.5 * length.norm() + 0.006) * footFrame.w,
                                 Vector3d(toe.x(), footHeight, toe.z()), 0.03});

        // Arm: shoulder ball, upper arm, elbow ball, forearm, hand (palm facing the thigh).
        const Vector3d shoulder = j("shoulder"), elbow = j("elbow"), wrist = j("radiocarpal");
        const Vector3d handTip = site.value(n("hand_tip"), wrist - Vector3d(0, 0.19, 0));
        g.addSphere(shoulder, 0.052, 14, 20,
                    Skin{n("shoulder"), QStringLiteral("vl5"), QString(), shoulder, elbow, 0.052});
        g.addCapsule(shoulder, elbow, 0.045, 0.036, 20, 24,
                     Skin{n("shoulder"), QStringLiteral("vl5"), n("elbow"), shoulder, elbow, 0.05});
        g.addSphere(elbow, 0.039, 12, 18,
                    Skin{n("elbow"), n("shoulder"), QString(), elbow, wrist, 0.039});
        g.addCapsule(elbow, wrist, 0.036, 0.026, 20, 24,
                     Skin{n("elbow"), n("shoulder"), n("radiocarpal"), elbow, wrist, 0.04});
        const Vector3d handAxis = handTip - wrist;
        const Vector3d handCentre = wrist + 0.5 * handAxis;
        g.addSuperellipsoid(handCentre, Frame::along(handAxis, Vector3d(sign, 0, 0)),
                            Vector3d(0.02, 0.044, 0.5 * handAxis.norm() + 0.004), 0.8, 0.7, 16, 20,
                            Skin{n("radiocarpal"), n("elbow"), QString(), wrist, handTip, 0.03});
        if (options.symmetric) {
            // The right limbs are the left ones mirrored, vertex for vertex.
            g.mirror(firstVertex, firstTriangle);
            break;
        }
    }

    DocumentContent content = g.finish();
    content.rig = rig;
    MeshGroup group;
    group.name = QStringLiteral("mannequin");
    group.materialIndex = 0;
    group.triangleOrder.resize(content.mesh.n_faces());
    for (int i = 0; i < int(group.triangleOrder.size()); ++i)
        group.triangleOrder[i] = i;
    content.groups.push_back(std::move(group));
    Material wood;
    wood.name = QStringLiteral("mannequin wood");
    wood.ambient = {0.30f, 0.24f, 0.17f, 1.0f};
    wood.diffuse = {0.78f, 0.61f, 0.42f, 1.0f};
    wood.specular = {0.25f, 0.22f, 0.18f, 1.0f};
    wood.shininess = 24.0f;
    content.materials.push_back(std::move(wood));
    content.hanimTemplate = QStringLiteral("loa1");
    content.inHanimFrame = true;
    content.unitsPerMetre = 1.0;
    return content;
}

} // namespace marionette
