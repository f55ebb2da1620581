#include "limitgizmo.h"

#include "kinematics/limitboundary.h"
#include "kinematics/rotation.h"
#include "model/rig.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace marionette {

namespace {

constexpr double kSnap = 5.0 * std::numbers::pi / 180.0;

bool nearBound(const AxisLimit &limit, double angle)
{
    const double a = limit.wrapNearMiddle(angle);
    return std::abs(a - limit.min) <= kLimitTolerance || std::abs(a - limit.max) <= kLimitTolerance;
}

/// Unit vector from `a` towards `b` on the sphere, a fraction `f` of the way.
Eigen::Vector3d slerpDirection(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double f)
{
    const double cosine = std::clamp(a.dot(b), -1.0, 1.0);
    const double omega = std::acos(cosine);
    if (omega < 1e-6 || std::abs(std::sin(omega)) < 1e-6)
        return ((1.0 - f) * a + f * b).normalized();
    return (std::sin((1.0 - f) * omega) * a + std::sin(f * omega) * b) / std::sin(omega);
}

/// Where the cursor ray meets the plane of an arc (or, seen edge-on, its point nearest the
/// arc's centre).
Eigen::Vector3d pointOnArcPlane(const GizmoView &view, const Eigen::Vector2d &pixel,
                                const Eigen::Vector3d &centre, const Eigen::Vector3d &normal)
{
    Eigen::Vector3d origin, direction;
    view.ray(pixel, &origin, &direction);
    const double denom = direction.dot(normal);
    if (std::abs(denom) > 0.15)
        return origin + (normal.dot(centre - origin) / denom) * direction;
    return origin + (centre - origin).dot(direction) * direction;
}

double snapped(double angle, bool snap)
{
    return snap ? std::round(angle / kSnap) * kSnap : angle;
}

} // namespace

LimitState poseLimitState(const DofLimits &limits, JointType type, const Eigen::Vector3d &angles)
{
    if (type == JointType::Fixed)
        return LimitState::Inside;
    if (!limits.contains(angles, type))
        return LimitState::Beyond;
    if (type == JointType::Hinge || limits.mode == LimitMode::EulerBox) {
        const int axes = type == JointType::Hinge ? 1 : 3;
        for (int k = 0; k < axes; ++k) {
            if (limits.locked[k] || limits.axis[k].isFree())
                continue;
            if (nearBound(limits.axis[k], angles[k]))
                return LimitState::AtLimit;
        }
        return LimitState::Inside;
    }
    const SwingTwistLimit &st = limits.swingTwist;
    const SwingTwist parts = st.decompose(Eigen::Quaterniond(ballRotation(angles)));
    if (!st.twistLocked && !st.twist.isFree() && nearBound(st.twist, parts.twist))
        return LimitState::AtLimit;
    const double swing = parts.swing.norm();
    if (!st.swingLocked && swing > 1e-6) {
        SwingTwist further = parts;
        further.swing *= (swing + kLimitTolerance) / swing;
        if (!st.contains(further))
            return LimitState::AtLimit;
    }
    return LimitState::Inside;
}

Eigen::Vector3d LimitGizmo::Arc::point(double angle) const
{
    return centre + radius * (Eigen::AngleAxisd(angle, axisDirection) * zeroDirection);
}

double LimitGizmo::Arc::angleOf(const Eigen::Vector3d &p, double near) const
{
    Eigen::Vector3d v = p - centre;
    v -= v.dot(axisDirection) * axisDirection;
    const double angle =
        std::atan2(axisDirection.dot(zeroDirection.cross(v)), zeroDirection.dot(v));
    return nearestTurn(angle, near);
}

std::optional<LimitGizmo> LimitGizmo::build(const Rig &rig,
                                            std::span<const Eigen::Matrix4d> posedWorld,
                                            JointId joint, const GizmoView &view, double radiusPx,
                                            const Eigen::Vector3d *reference)
{
    const RigJoint *j = rig.joint(joint);
    if (!j || j->type == JointType::Fixed)
        return std::nullopt;
    const std::optional<JointFrame> frame = JointFrame::of(rig, posedWorld, joint, reference);
    if (!frame)
        return std::nullopt;
    LimitGizmo gizmo;
    gizmo.m_joint = joint;
    gizmo.m_type = j->type;
    gizmo.m_limits = j->limits;
    gizmo.m_frame = *frame;
    gizmo.m_radius = radiusPx * view.unitsPerPixel(frame->pivot);
    gizmo.m_reference = j->limits.project(frame->angles, j->type);
    gizmo.m_state = poseLimitState(j->limits, j->type, j->pose);
    if (j->type == JointType::Ball && j->limits.mode == LimitMode::SwingTwist)
        gizmo.buildSwingTwist(j->pose);
    else
        gizmo.buildBox(*j, j->pose);
    if (gizmo.m_arcs.empty() && gizmo.m_rim.empty())
        return std::nullopt;
    return gizmo;
}

void LimitGizmo::buildBox(const RigJoint &joint, const Eigen::Vector3d &current)
{
    const LimitBoundary boundary = sampleLimitBoundary(m_limits, m_type, kSamples, m_reference);
    const bool ball = m_type == JointType::Ball;
    const Eigen::Matrix3d axes =
        ball ? Eigen::Matrix3d(m_frame.restFrame * ballAngleAxes(m_reference))
             : Eigen::Matrix3d::Zero();
    const Eigen::Vector3d bone = m_frame.boneDirection(joint, m_reference);
    const Eigen::Matrix3d posed = m_frame.restFrame * jointPoseRotation(joint, m_reference);
    for (int k = 0; k < (ball ? 3 : 1); ++k) {
        const std::vector<Eigen::Vector3d> &samples = boundary.arcs[k];
        if (samples.size() < 2)
            continue;
        Arc arc;
        arc.axis = k;
        arc.centre = m_frame.pivot;
        arc.axisDirection = ball ? Eigen::Vector3d(axes.col(k).normalized())
                                 : Eigen::Vector3d((m_frame.restFrame * joint.axis).normalized());
        // The bone's sweep about the axis; a bone along the axis (a twist) sweeps nothing, so
        // the arc then follows the posed frame's next axis instead.
        Eigen::Vector3d u = bone - bone.dot(arc.axisDirection) * arc.axisDirection;
        if (u.norm() < 0.2) {
            for (int other = 1; other <= 2 && u.norm() < 0.2; ++other) {
                const Eigen::Vector3d e = posed.col((k + other) % 3);
                u = e - e.dot(arc.axisDirection) * arc.axisDirection;
            }
        }
        u.normalize();
        arc.zeroDirection = Eigen::AngleAxisd(-m_reference[k], arc.axisDirection) * u;
        arc.radius = m_radius * (ball ? 0.7 + 0.15 * k : 1.0);
        for (const Eigen::Vector3d &s : samples)
            arc.angles.push_back(s[k]);
        const double middle = 0.5 * (arc.angles.front() + arc.angles.back());
        arc.needle = nearestTurn(current[k], middle);
        m_handles.push_back({{m_joint, BoxMin, k}, arc.point(arc.angles.front())});
        m_handles.push_back({{m_joint, BoxMax, k}, arc.point(arc.angles.back())});
        m_arcs.push_back(std::move(arc));
    }
}

void LimitGizmo::buildSwingTwist(const Eigen::Vector3d &current)
{
    const SwingTwistLimit &st = m_limits.swingTwist;
    const LimitBoundary boundary = sampleLimitBoundary(m_limits, m_type, kSamples, m_reference);
    const Eigen::Matrix3d &F = m_frame.restFrame;
    const Eigen::Vector3d t = st.twistAxis.normalized();
    m_capApex = centre() + m_radius * (F * t);
    m_rimDirections = boundary.rimDirections;
    for (const Eigen::Vector3d &d : boundary.rimDirections)
        m_rim.push_back(centre() + m_radius * (F * d));
    for (size_t i = 0; i < boundary.rimHandles.size(); ++i) {
        const Eigen::Vector3d d = ballRotation(boundary.rimHandles[i]) * t;
        m_handles.push_back({{m_joint, SwingRim, int(i)}, centre() + m_radius * (F * d)});
    }
    m_bonePoint = centre() + m_radius * (F * (ballRotation(current) * t));

    if (boundary.twistEnds.size() == 2) {
        const SwingTwist ref =
            st.project(st.decompose(Eigen::Quaterniond(ballRotation(m_reference))));
        const Eigen::Quaterniond swing = st.compose(SwingTwist{ref.swing, 0.0});
        Arc arc;
        arc.axis = 3;
        arc.axisDirection = (F * (swing * t)).normalized();
        arc.zeroDirection = (F * (swing * st.swingAxis.normalized())).normalized();
        arc.centre = centre() + 0.55 * m_radius * arc.axisDirection;
        arc.radius = 0.45 * m_radius;
        for (int i = 0; i < kSamples; ++i)
            arc.angles.push_back(st.twist.min +
                                 (st.twist.max - st.twist.min) * i / (kSamples - 1.0));
        const SwingTwist now = st.decompose(Eigen::Quaterniond(ballRotation(current)));
        arc.needle = nearestTurn(now.twist, 0.5 * (st.twist.min + st.twist.max));
        m_handles.push_back({{m_joint, TwistMin, 0}, arc.point(arc.angles.front())});
        m_handles.push_back({{m_joint, TwistMax, 0}, arc.point(arc.angles.back())});
        m_arcs.push_back(std::move(arc));
    }
}

std::vector<std::vector<Eigen::Vector3d>> LimitGizmo::capRings(int rings) const
{
    std::vector<std::vector<Eigen::Vector3d>> out;
    const Eigen::Vector3d t = m_limits.swingTwist.twistAxis.normalized();
    for (int r = 1; r <= rings; ++r) {
        std::vector<Eigen::Vector3d> ring;
        ring.reserve(m_rimDirections.size());
        for (const Eigen::Vector3d &d : m_rimDirections)
            ring.push_back(centre() + m_radius * (m_frame.restFrame *
                                                  slerpDirection(t, d, double(r) / rings)));
        out.push_back(std::move(ring));
    }
    return out;
}

const LimitGizmo::Arc *LimitGizmo::arcFor(int axis) const
{
    for (const Arc &arc : m_arcs) {
        if (arc.axis == axis)
            return &arc;
    }
    return nullptr;
}

GizmoPartRef LimitGizmo::hitTest(const GizmoView &view, const Eigen::Vector2d &pixel,
                                 double tolerancePx) const
{
    GizmoPartRef best;
    double bestDistance = tolerancePx;
    for (const HandlePoint &handle : m_handles) {
        const Eigen::Vector3d p = view.project(handle.position);
        if (p.z() > 1.0)
            continue;
        const double d = (p.head<2>() - pixel).norm();
        if (d <= bestDistance) {
            bestDistance = d;
            best = handle.part;
        }
    }
    return best;
}

bool LimitGizmo::dragTo(const GizmoPartRef &part, const GizmoView &view,
                        const Eigen::Vector2d &pixel, bool snap, DofLimits *limits,
                        Eigen::Vector3d *pose) const
{
    if (part.joint != m_joint)
        return false;
    *limits = m_limits;
    *pose = m_reference;
    const SwingTwistLimit &st = m_limits.swingTwist;
    switch (part.kind) {
    case BoxMin:
    case BoxMax: {
        const Arc *arc = arcFor(part.index);
        if (!arc)
            return false;
        AxisLimit &axis = limits->axis[part.index];
        const bool isMin = part.kind == BoxMin;
        const Eigen::Vector3d p = pointOnArcPlane(view, pixel, arc->centre, arc->axisDirection);
        double angle = snapped(arc->angleOf(p, isMin ? axis.min : axis.max), snap);
        angle = isMin ? std::clamp(angle, -kFullTurnRad, axis.max)
                      : std::clamp(angle, axis.min, kFullTurnRad);
        (isMin ? axis.min : axis.max) = angle;
        (*pose)[part.index] = angle;
        return true;
    }
    case TwistMin:
    case TwistMax: {
        const Arc *arc = arcFor(3);
        if (!arc)
            return false;
        AxisLimit &twist = limits->swingTwist.twist;
        const bool isMin = part.kind == TwistMin;
        const Eigen::Vector3d p = pointOnArcPlane(view, pixel, arc->centre, arc->axisDirection);
        double angle = snapped(arc->angleOf(p, isMin ? twist.min : twist.max), snap);
        angle = isMin ? std::clamp(angle, -std::numbers::pi, twist.max)
                      : std::clamp(angle, twist.min, std::numbers::pi);
        (isMin ? twist.min : twist.max) = angle;
        const SwingTwist ref =
            st.project(st.decompose(Eigen::Quaterniond(ballRotation(m_reference))));
        const Eigen::Quaterniond q = limits->swingTwist.compose(SwingTwist{ref.swing, angle});
        *pose = ballAnglesNear(q.toRotationMatrix(), m_reference);
        return true;
    }
    case SwingRim: {
        if (part.index < 0 || part.index > 3 || m_rim.empty())
            return false;
        Eigen::Vector3d origin, direction;
        view.ray(pixel, &origin, &direction);
        // The cursor's point on the gizmo's sphere (or the ray's point nearest it).
        const Eigen::Vector3d oc = origin - centre();
        const double b = oc.dot(direction);
        const double c = oc.squaredNorm() - m_radius * m_radius;
        const double disc = b * b - c;
        const double s = disc >= 0.0 ? -b - std::sqrt(disc) : -b;
        const Eigen::Vector3d d =
            (m_frame.restFrame.transpose() * (origin + s * direction - centre())).normalized();
        const Eigen::Vector3d t = st.twistAxis.normalized();
        const Eigen::Vector3d u = st.swingAxis.normalized();
        const Eigen::Vector3d v = st.swingAxisV().normalized();
        const Eigen::Vector3d swingAxes[4] = {u, v, -u, -v};
        const Eigen::Vector2d planeAxes[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
        // The swing about A moves the bone towards A × t.
        const Eigen::Vector3d towards = swingAxes[part.index].cross(t);
        double angle = std::atan2(d.dot(towards), d.dot(t));
        angle = std::clamp(snapped(angle, snap), 0.0, std::numbers::pi);
        limits->swingTwist.swing[part.index] = angle;
        const SwingTwist ref =
            st.project(st.decompose(Eigen::Quaterniond(ballRotation(m_reference))));
        const Eigen::Quaterniond q =
            limits->swingTwist.compose(SwingTwist{angle * planeAxes[part.index], ref.twist});
        *pose = ballAnglesNear(q.toRotationMatrix(), m_reference);
        return true;
    }
    default:
        break;
    }
    return false;
}

} // namespace marionette
