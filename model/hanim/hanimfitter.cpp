#include "hanimfitter.h"

#include "hanimnames.h"

#include <Eigen/Geometry>
#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace marionette {

namespace {

using Eigen::Vector2f;
using Eigen::Vector3d;

int dominantAxis(const Vector3d &d)
{
    int a = 0;
    for (int i = 1; i < 3; ++i) {
        if (std::abs(d[i]) > std::abs(d[a]))
            a = i;
    }
    return a;
}

Vector2f toPlane(int axis, const Vector3d &p)
{
    return Vector2f(float(p[(axis + 1) % 3]), float(p[(axis + 2) % 3]));
}

Vector3d fromPlane(int axis, double value, const Vector2f &q)
{
    Vector3d p;
    p[axis] = value;
    p[(axis + 1) % 3] = q.x();
    p[(axis + 2) % 3] = q.y();
    return p;
}

/// Point on the line through a and b at height y.
Vector3d atHeight(const Vector3d &a, const Vector3d &b, double y)
{
    const double dy = b.y() - a.y();
    const double t = std::abs(dy) > 1e-12 ? (y - a.y()) / dy : 0.0;
    return a + t * (b - a);
}

/// Limits the horizontal (x, z) distance between p and `from` to `limit` (p keeps its y).
Vector3d limitShift(const Vector3d &from, Vector3d p, double limit)
{
    const Eigen::Vector2d d(p.x() - from.x(), p.z() - from.z());
    const double n = d.norm();
    if (n > limit) {
        p.x() = from.x() + d.x() * (limit / n);
        p.z() = from.z() + d.y() * (limit / n);
    }
    return p;
}

} // namespace

HanimFitter::HanimFitter(const MeshSlicer &mesh, const Rig &rig, double scale)
    : m_mesh(mesh), m_rig(rig), m_scale(scale)
{
    const std::vector<Eigen::Matrix4d> world = rig.restWorldMatrices();
    m_joints.resize(rig.jointCount());
    m_restWorldRotations.resize(rig.jointCount());
    for (int i = 0; i < rig.jointCount(); ++i) {
        const RigJoint &r = rig.joints()[i];
        Joint &j = m_joints[i];
        j.parent = rig.indexOf(r.parent);
        j.position = scale * world[i].topRightCorner<3, 1>();
        m_restWorldRotations[i] = world[i].topLeftCorner<3, 3>();
        QString name = r.hanimName;
        if (name.isEmpty())
            name = hanim::jointNameForAlias(r.name);
        else if (!hanim::isJointName(name))
            name = hanim::jointNameForAlias(name);
        j.name = name;
        j.side = hanim::isLeftSide(name) ? 1 : (hanim::isRightSide(name) ? -1 : 0);
        const QString base = j.side != 0 ? name.mid(2) : name;
        if (name.isEmpty())
            j.role = Role::Other;
        else if (base == QLatin1String("hip"))
            j.role = Role::Hip;
        else if (base == QLatin1String("knee"))
            j.role = Role::Knee;
        else if (base == QLatin1String("talocrural"))
            j.role = Role::Ankle;
        else if (base == QLatin1String("shoulder"))
            j.role = Role::Shoulder;
        else if (base == QLatin1String("elbow"))
            j.role = Role::Elbow;
        else if (base == QLatin1String("radiocarpal"))
            j.role = Role::Wrist;
        else if (j.side == 0)
            j.role = Role::Midline;
    }
    m_partner.assign(m_joints.size(), -1);
    for (int i = 0; i < int(m_joints.size()); ++i) {
        if (m_joints[i].side == 0)
            continue;
        const QString other = hanim::mirrorName(m_joints[i].name);
        for (int k = 0; k < int(m_joints.size()); ++k) {
            if (m_joints[k].name == other)
                m_partner[i] = k;
        }
    }
    // Joints below an ankle are the foot's, below a wrist the hand's.
    for (int i = 0; i < int(m_joints.size()); ++i) {
        for (int p = m_joints[i].parent; p >= 0; p = m_joints[p].parent) {
            if (m_joints[p].role == Role::Ankle) {
                m_joints[i].role = Role::Foot;
                break;
            }
            if (m_joints[p].role == Role::Wrist) {
                m_joints[i].role = Role::Hand;
                break;
            }
        }
    }
}

int HanimFitter::find(Role role, int side) const
{
    for (int i = 0; i < int(m_joints.size()); ++i) {
        if (m_joints[i].role == role && m_joints[i].side == side)
            return i;
    }
    return -1;
}

bool HanimFitter::isDescendant(int joint, int ancestor) const
{
    for (int p = m_joints[joint].parent; p >= 0; p = m_joints[p].parent) {
        if (p == ancestor)
            return true;
    }
    return false;
}

void HanimFitter::shiftDescendants(int joint, const Vector3d &delta)
{
    for (int i = 0; i < int(m_joints.size()); ++i) {
        if (isDescendant(i, joint))
            m_joints[i].position += delta;
    }
}

bool HanimFitter::inside(const Vector3d &p) const
{
    return m_mesh.section(1, float(p.y())).contains(toPlane(1, p));
}

namespace {

bool tubeIn(const MeshSection &s, const Vector2f &q, double radius)
{
    if (!s.contains(q))
        return false;
    const Vector2f dirs[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const Vector2f &d : dirs) {
        if (!(s.exitDistance(q, d) < radius))
            return false;
    }
    return true;
}

} // namespace

bool HanimFitter::isTube(int axis, const Vector3d &p, double radius) const
{
    return tubeIn(m_mesh.section(axis, float(p[axis])), toPlane(axis, p), radius);
}

double HanimFitter::poseLimb(int root, const std::vector<int> &chain, int side, double minDegrees,
                             double maxDegrees, double radius, bool moveRoot, const Vector3d &axis)
{
    const Vector3d s = m_joints[root].position;
    std::vector<Vector3d> points = {s};
    for (int j : chain)
        points.push_back(m_joints[j].position);
    double total = 0.0;
    for (size_t i = 1; i < points.size(); ++i)
        total += (points[i] - points[i - 1]).norm();
    if (!(total > 0.0))
        return std::nan("");
    // Point and direction at fraction f of the chain.
    const auto along = [&](double f, Vector3d *direction) {
        double d = f * total;
        for (size_t i = 1; i < points.size(); ++i) {
            const Vector3d seg = points[i] - points[i - 1];
            const double len = seg.norm();
            if (d <= len || i + 1 == points.size()) {
                *direction = len > 0 ? Vector3d(seg / len) : Vector3d(Vector3d::UnitY());
                return Vector3d(points[i - 1] + seg * (len > 0 ? std::min(d / len, 1.0) : 0.0));
            }
            d -= len;
        }
        return points.back();
    };
    const auto turn = [&](double degrees) {
        return Eigen::AngleAxisd(side * degrees / 180.0 * std::numbers::pi, axis)
            .toRotationMatrix();
    };
    // Candidates in each section: the point itself, then the centres of the pieces near it
    // (the mesh's limb may be a little off the template's).
    const float reach = float(0.15 * m_scale);
    const float cell = float(0.01 * m_scale);
    struct Trial
    {
        double degrees;
        int score;
        Vector3d offset;
    };
    std::vector<Trial> trials;
    int best = 0;
    for (double degrees = minDegrees; degrees <= maxDegrees + 1e-9; degrees += 5.0) {
        const Eigen::Matrix3d r = turn(degrees);
        Trial trial{degrees, 0, Vector3d::Zero()};
        for (double f : {0.3, 0.45, 0.6, 0.75, 0.9}) {
            Vector3d direction = Vector3d::UnitY();
            const Vector3d q3 = s + r * (along(f, &direction) - s);
            const int axis = dominantAxis(r * direction);
            const MeshSection section = m_mesh.section(axis, float(q3[axis]));
            const Vector2f q = toPlane(axis, q3);
            if (tubeIn(section, q, radius)) {
                ++trial.score;
                continue;
            }
            std::vector<Vector2f> candidates;
            for (const MeshSection::Cluster &c : section.clusters(cell)) {
                if ((c.centroid - q).norm() < reach)
                    candidates.push_back(c.centroid);
            }
            std::sort(candidates.begin(), candidates.end(),
                      [&](const Vector2f &a, const Vector2f &b) {
                          return (a - q).squaredNorm() < (b - q).squaredNorm();
                      });
            for (const Vector2f &c : candidates) {
                if (tubeIn(section, c, radius)) {
                    ++trial.score;
                    trial.offset += fromPlane(axis, 0.0, c - q);
                    break;
                }
            }
        }
        if (trial.score > 0)
            trial.offset /= trial.score;
        best = std::max(best, trial.score);
        trials.push_back(trial);
    }
    if (best < 3)
        return std::nan("");
    std::vector<const Trial *> tied;
    for (const Trial &t : trials) {
        if (t.score == best)
            tied.push_back(&t);
    }
    const Trial &chosen = *tied[(tied.size() - 1) / 2];
    const Eigen::Matrix3d r = turn(chosen.degrees);
    for (int i = 0; i < int(m_joints.size()); ++i) {
        if (isDescendant(i, root))
            m_joints[i].position = s + r * (m_joints[i].position - s) + chosen.offset;
    }
    if (moveRoot)
        m_joints[root].position += chosen.offset;
    return chosen.degrees;
}

bool HanimFitter::settle(int axis, Vector3d *p, Mode u, Mode v, double maxShift) const
{
    const MeshSection s = m_mesh.section(axis, float((*p)[axis]));
    if (s.isEmpty())
        return false;
    const Vector2f start = toPlane(axis, *p);
    Vector2f q = start;
    if (!s.contains(q)) {
        // Step onto the nearest wall and a little past it, else try the nearest piece's centre.
        const Vector2f wall = s.closestOutlinePoint(q);
        const Vector2f d = wall - q;
        const Vector2f candidate =
            wall + (d.norm() > 0 ? d.normalized() : Vector2f(0, 0)) * float(0.01 * m_scale);
        if (s.contains(candidate)) {
            q = candidate;
        } else {
            bool found = false;
            for (const MeshSection::Cluster &c : s.clusters(float(0.01 * m_scale))) {
                if (c.box.exteriorDistance(q) < maxShift && s.contains(c.centroid)) {
                    q = c.centroid;
                    found = true;
                    break;
                }
            }
            if (!found)
                return false;
        }
    }
    const Mode modes[2] = {u, v};
    for (int iteration = 0; iteration < 4; ++iteration) {
        for (int i = 0; i < 2; ++i) {
            Vector2f e = Vector2f::Zero();
            e[i] = 1.0f;
            const float plus = s.exitDistance(q, e);
            const float minus = s.exitDistance(q, -e);
            if (!std::isfinite(plus) || !std::isfinite(minus) || (plus <= 0 && minus <= 0))
                continue;
            float move = 0.0f;
            if (modes[i] == Mode::Centre) {
                move = 0.5f * (plus - minus);
            } else {
                const float margin = 0.15f * (plus + minus);
                if (plus < margin)
                    move = -(margin - plus);
                else if (minus < margin)
                    move = margin - minus;
            }
            const Vector2f moved = q + move * e;
            if (s.contains(moved))
                q = moved;
        }
    }
    Vector2f shift = q - start;
    if (shift.norm() > maxShift) {
        // A limited move must still end inside; allow a little more than the limit rather
        // than leave the joint outside the body.
        const Vector2f limited = start + shift * float(maxShift / shift.norm());
        if (s.contains(limited))
            shift = limited - start;
        else if (shift.norm() > 1.5 * maxShift)
            return false;
    }
    *p = fromPlane(axis, (*p)[axis], start + shift);
    return true;
}

void HanimFitter::noteKept(int joint)
{
    m_notes << QCoreApplication::translate("PlaceAtOrigin",
                                           "%1: no limb found, kept the scaled template position.")
                   .arg(m_joints[joint].name);
}

void HanimFitter::fitMidline()
{
    for (int i = 0; i < int(m_joints.size()); ++i) {
        Joint &j = m_joints[i];
        bool ok = true;
        if (j.role == Role::Midline) {
            // Between spread legs the root's height may be outside the body: look a little
            // higher (then lower) on the midline first.
            const double height = m_mesh.bounds().sizes().y();
            for (int step = 1; step <= 24 && !inside(j.position); ++step) {
                const double dy = (step % 2 ? 1 : -1) * 0.01 * height * ((step + 1) / 2);
                const Vector3d p = j.position + Vector3d(0, dy, 0);
                if (inside(p))
                    j.position = p;
            }
            // Centred left-right, kept front-back (the spine is at the back).
            ok = settle(1, &j.position, Mode::Inside, Mode::Centre, 0.1 * m_scale);
        } else if (j.role == Role::Other) {
            ok = settle(1, &j.position, Mode::Inside, Mode::Inside, 0.05 * m_scale);
        }
        if (!ok)
            noteKept(i);
    }
}

void HanimFitter::fitLeg(int side)
{
    const double height = m_mesh.bounds().sizes().y();
    const double k = m_scale;
    const int hip = find(Role::Hip, side);
    const int knee = find(Role::Knee, side);
    const int ankle = find(Role::Ankle, side);
    if (hip >= 0 && knee >= 0) {
        // Leg pose: straight down to spread (an X-pose), or slightly crossed.
        std::vector<int> chain = {knee};
        if (ankle >= 0)
            chain.push_back(ankle);
        const double angle = poseLimb(hip, chain, side, -10.0, 45.0, 0.2 * k, false);
        if (std::isnan(angle))
            m_notes << QCoreApplication::translate(
                           "PlaceAtOrigin",
                           "%1: the leg was not found in the mesh; its template pose was kept.")
                           .arg(m_joints[hip].name);
        else if (std::abs(angle) >= 10.0)
            m_notes << QCoreApplication::translate("PlaceAtOrigin",
                                                   "%1: leg spread %2° from straight down.")
                           .arg(m_joints[hip].name)
                           .arg(angle);
    }
    if (hip >= 0 && knee >= 0) {
        // The hip is hidden in the pelvis: follow the thigh from just below the crotch (where the
        // legs separate) and extend its centre line up to the hip's height.
        const Vector3d h0 = m_joints[hip].position, k0 = m_joints[knee].position;
        double separated = std::nan("");
        for (double y = h0.y() - 0.01 * height; y > k0.y() + 0.3 * (h0.y() - k0.y());
             y -= 0.01 * height) {
            if (isTube(1, atHeight(h0, k0, y), 0.13 * k)) {
                separated = y;
                break;
            }
        }
        Vector3d fitted = h0;
        bool ok = false;
        if (std::isfinite(separated)) {
            const double y1 = separated - 0.02 * height;
            const double y2 = y1 - 0.3 * (y1 - k0.y());
            Vector3d c1 = atHeight(h0, k0, y1), c2 = atHeight(h0, k0, y2);
            if (settle(1, &c1, Mode::Centre, Mode::Centre, 0.1 * k) &&
                settle(1, &c2, Mode::Centre, Mode::Centre, 0.1 * k) && y1 - y2 > 1e-9) {
                Vector3d up = c1 + (c1 - c2) * ((h0.y() - y1) / (y1 - y2));
                up = limitShift(c1, up, 0.08 * k);
                fitted = Vector3d(up.x(), h0.y(), up.z());
                if (!inside(fitted))
                    fitted = Vector3d(c1.x(), h0.y(), c1.z());
                ok = inside(fitted);
            }
        }
        if (!ok) {
            fitted = h0;
            if (!settle(1, &fitted, Mode::Inside, Mode::Inside, 0.05 * k))
                noteKept(hip);
        }
        m_joints[hip].position = fitted;
        shiftDescendants(hip, fitted - h0);
    }
    if (knee >= 0) {
        Vector3d p = m_joints[knee].position;
        if (settle(1, &p, Mode::Centre, Mode::Centre, 0.08 * k))
            shiftDescendants(knee, p - m_joints[knee].position);
        else
            noteKept(knee);
        m_joints[knee].position = p;
    }
    if (ankle >= 0) {
        // The ankle's own section cuts the whole foot: use the shin just above it instead.
        const Vector3d a0 = m_joints[ankle].position;
        const Vector3d top = knee >= 0 ? m_joints[knee].position : a0 + Vector3d(0, 0.4 * k, 0);
        const double y1 = a0.y() + 0.04 * height, y2 = a0.y() + 0.08 * height;
        Vector3d fitted = a0;
        bool ok = false;
        if (y2 < top.y()) {
            Vector3d s1 = atHeight(top, a0, y1), s2 = atHeight(top, a0, y2);
            if (settle(1, &s1, Mode::Centre, Mode::Centre, 0.06 * k) &&
                settle(1, &s2, Mode::Centre, Mode::Centre, 0.06 * k)) {
                Vector3d down = s1 + (s1 - s2) * ((y1 - a0.y()) / (y2 - y1));
                down = limitShift(s1, down, 0.04 * k);
                fitted = Vector3d(down.x(), a0.y(), down.z());
                if (!inside(fitted))
                    fitted = Vector3d(s1.x(), a0.y(), s1.z());
                ok = inside(fitted);
            }
        }
        if (!ok) {
            fitted = a0;
            if (!settle(1, &fitted, Mode::Inside, Mode::Inside, 0.04 * k))
                noteKept(ankle);
        }
        m_joints[ankle].position = fitted;
        shiftDescendants(ankle, fitted - a0);
    }
    // Foot joints: centred in the foot's section across its length (width and thickness).
    for (int i = 0; i < int(m_joints.size()); ++i) {
        Joint &j = m_joints[i];
        if (j.role != Role::Foot || j.side != side || j.parent < 0)
            continue;
        Vector3d p = j.position;
        const int axis = dominantAxis(p - m_joints[j.parent].position);
        if (settle(axis, &p, Mode::Centre, Mode::Centre, 0.05 * k))
            shiftDescendants(i, p - j.position);
        else
            noteKept(i);
        j.position = p;
    }
}

void HanimFitter::fitArm(int side)
{
    const double k = m_scale;
    const int shoulder = find(Role::Shoulder, side);
    const int elbow = find(Role::Elbow, side);
    const int wrist = find(Role::Wrist, side);
    const int sideIndex = side > 0 ? 0 : 1;
    if (shoulder >= 0 && elbow >= 0) {
        // Arm pose: from hanging down (I-pose) through the A-pose to horizontal (T-pose) and a
        // little above.
        std::vector<int> chain = {elbow};
        if (wrist >= 0)
            chain.push_back(wrist);
        const double angle = poseLimb(shoulder, chain, side, 0.0, 100.0, 0.18 * k, true);
        if (std::isnan(angle)) {
            m_notes << QCoreApplication::translate(
                           "PlaceAtOrigin",
                           "%1: the arm was not found in the mesh; its template pose was kept.")
                           .arg(m_joints[shoulder].name);
        } else {
            m_armAngle[sideIndex] = angle;
            if (angle != 0.0)
                m_notes << QCoreApplication::translate(
                               "PlaceAtOrigin",
                               "%1: arm raised %2° from hanging (0° = I-pose, 90° = T-pose).")
                               .arg(m_joints[shoulder].name)
                               .arg(angle);
        }
        const Vector3d s = m_joints[shoulder].position;

        // Shoulder: like the hip, from the upper arm once it is clear of the trunk.
        const Vector3d e = m_joints[elbow].position;
        const double upper = (e - s).norm();
        const Vector3d dir = (e - s) / std::max(upper, 1e-12);
        const int axis = dominantAxis(dir);
        double clear = -1.0;
        for (double t = 0.1; t <= 0.7; t += 0.05) {
            if (isTube(axis, s + t * upper * dir, 0.1 * k)) {
                clear = t;
                break;
            }
        }
        Vector3d fitted = s;
        if (clear >= 0.0) {
            const double t1 = std::min(clear + 0.05, 0.6), t2 = std::min(t1 + 0.3, 0.9);
            Vector3d c1 = s + t1 * upper * dir, c2 = s + t2 * upper * dir;
            if (settle(axis, &c1, Mode::Centre, Mode::Centre, 0.06 * k) &&
                settle(axis, &c2, Mode::Centre, Mode::Centre, 0.06 * k) &&
                std::abs(c1[axis] - c2[axis]) > 1e-9) {
                Vector3d back = c1 + (c1 - c2) * ((s[axis] - c1[axis]) / (c1[axis] - c2[axis]));
                back = limitShift(s, back, 0.06 * k);
                if (inside(back))
                    fitted = back;
            }
        } else {
            m_notes << QCoreApplication::translate(
                           "PlaceAtOrigin",
                           "%1: the upper arm touches the trunk; the shoulder keeps its template "
                           "position.")
                           .arg(m_joints[shoulder].name);
        }
        m_joints[shoulder].position = fitted;
        shiftDescendants(shoulder, fitted - s);

        Vector3d p = m_joints[elbow].position;
        const int elbowAxis = dominantAxis(p - fitted);
        if (settle(elbowAxis, &p, Mode::Centre, Mode::Centre, 0.08 * k))
            shiftDescendants(elbow, p - m_joints[elbow].position);
        else
            noteKept(elbow);
        m_joints[elbow].position = p;
    }
    if (wrist >= 0 && elbow >= 0) {
        Vector3d p = m_joints[wrist].position;
        int axis = dominantAxis(p - m_joints[elbow].position);
        bool ok = settle(axis, &p, Mode::Centre, Mode::Centre, 0.06 * k);
        if (!ok) {
            // The forearm is not where the upper arm points: the elbow is bent. Swing the
            // forearm forwards or backwards about the elbow to find it.
            if (!std::isnan(poseLimb(elbow, {wrist}, 1, -100.0, 30.0, 0.18 * k, false,
                                     Vector3d::UnitX()))) {
                p = m_joints[wrist].position;
                axis = dominantAxis(p - m_joints[elbow].position);
                ok = settle(axis, &p, Mode::Centre, Mode::Centre, 0.06 * k);
            }
        }
        if (ok)
            shiftDescendants(wrist, p - m_joints[wrist].position);
        else
            noteKept(wrist);
        m_joints[wrist].position = ok ? p : m_joints[wrist].position;
    }
    // Hand joints move with the wrist and are only kept inside (fingers may be one mitten).
    for (int i = 0; i < int(m_joints.size()); ++i) {
        Joint &j = m_joints[i];
        if (j.role != Role::Hand || j.side != side || j.parent < 0)
            continue;
        Vector3d p = j.position;
        const int axis = dominantAxis(p - m_joints[j.parent].position);
        if (settle(axis, &p, Mode::Inside, Mode::Inside, 0.02 * k))
            shiftDescendants(i, p - j.position);
        j.position = p;
    }
}

void HanimFitter::mirrorLeftToRight()
{
    for (int i = 0; i < int(m_joints.size()); ++i) {
        Joint &j = m_joints[i];
        if (j.side < 0 && m_partner[i] >= 0) {
            const Vector3d &left = m_joints[m_partner[i]].position;
            j.position = Vector3d(-left.x(), left.y(), left.z());
        } else if (j.side == 0 && !j.name.isEmpty()) {
            j.position.x() = 0.0;
        }
    }
}

void HanimFitter::fit()
{
    if (m_mirror) {
        // H-Anim's default centres are not symmetric (the right leg stands 1–3 cm nearer the
        // midline): start both sides from the left, fit the left, mirror it.
        mirrorLeftToRight();
        fitMidline();
        fitLeg(1);
        fitArm(1);
        mirrorLeftToRight();
        m_armAngle[1] = m_armAngle[0];
        m_notes << QCoreApplication::translate(
            "PlaceAtOrigin", "The mesh is mirror-symmetric across x = 0: the left side was "
                             "fitted and mirrored onto the right.");
        return;
    }
    fitMidline();
    for (int side : {1, -1}) {
        fitLeg(side);
        fitArm(side);
    }
}

Rig HanimFitter::fittedRig() const
{
    Rig rig = m_rig;
    for (int i = 0; i < int(m_joints.size()); ++i) {
        RigJoint j = rig.joints()[i];
        const int parent = m_joints[i].parent;
        j.offset = parent >= 0 ? Vector3d(m_restWorldRotations[parent].transpose() *
                                          (m_joints[i].position - m_joints[parent].position))
                               : m_joints[i].position;
        rig.setJoint(j);
    }
    return rig;
}

} // namespace marionette
