#include "limitboundary.h"

#include "rotation.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace marionette {

namespace {

/// Pose angles of a rotation, the Euler solution nearest to `near`.
Eigen::Vector3d anglesOf(const Eigen::Quaterniond &q, const Eigen::Vector3d &near)
{
    const std::array<Eigen::Vector3d, 2> solutions = ballAngleSolutions(q.toRotationMatrix());
    Eigen::Vector3d best = solutions[0];
    double bestDistance = INFINITY;
    for (Eigen::Vector3d s : solutions) {
        for (int k = 0; k < 3; ++k)
            s[k] = nearestTurn(s[k], near[k]);
        const double d = (s - near).squaredNorm();
        if (d < bestDistance) {
            bestDistance = d;
            best = s;
        }
    }
    return best;
}

void sampleBox(const DofLimits &limits, int axisCount, int samples,
               const Eigen::Vector3d &reference, LimitBoundary *out)
{
    for (int k = 0; k < axisCount; ++k) {
        const AxisLimit &limit = limits.axis[k];
        if (limit.isFree() || limits.locked[k])
            continue;
        std::vector<Eigen::Vector3d> &arc = out->arcs[k];
        arc.reserve(samples);
        for (int i = 0; i < samples; ++i) {
            Eigen::Vector3d a = reference;
            // Exact ends: the handles must be the bounds themselves.
            a[k] = i == 0 ? limit.min
                          : (i + 1 == samples
                                 ? limit.max
                                 : limit.min + (limit.max - limit.min) * i / (samples - 1.0));
            arc.push_back(a);
        }
    }
}

void sampleSwingTwist(const SwingTwistLimit &st, int samples, const Eigen::Vector3d &reference,
                      LimitBoundary *out)
{
    const SwingTwist ref = st.decompose(Eigen::Quaterniond(ballRotation(reference)));
    if (!st.swingLocked) {
        // The rim, quadrant by quadrant: x = a·cos φ, y = b·sin φ with each quadrant's own
        // semi-axes. Angles at the rim are the ones nearest the previous sample, so the loop
        // has no jumps of a whole turn.
        Eigen::Vector3d previous = reference;
        out->rim.reserve(samples + 1);
        out->rimDirections.reserve(samples + 1);
        for (int i = 0; i <= samples; ++i) {
            const double phi = 2.0 * std::numbers::pi * (i % samples) / samples;
            const Eigen::Vector2d unit(std::cos(phi), std::sin(phi));
            const Eigen::Vector2d axes = st.quadrantSemiAxes(unit);
            SwingTwist parts{{axes.x() * unit.x(), axes.y() * unit.y()}, ref.twist};
            parts = st.project(parts); // clamps the twist; the swing is on the rim already
            const Eigen::Quaterniond q = st.compose(parts);
            previous = anglesOf(q, previous);
            out->rim.push_back(previous);
            out->rimDirections.push_back(q * st.twistAxis);
        }
        for (int d = 0; d < 4; ++d) {
            const double h = st.swing[d];
            const Eigen::Vector2d s = d == SwingPlusU    ? Eigen::Vector2d(h, 0)
                                      : d == SwingPlusV  ? Eigen::Vector2d(0, h)
                                      : d == SwingMinusU ? Eigen::Vector2d(-h, 0)
                                                         : Eigen::Vector2d(0, -h);
            const SwingTwist parts = st.project(SwingTwist{s, ref.twist});
            out->rimHandles.push_back(anglesOf(st.compose(parts), reference));
        }
    }
    if (!st.twistLocked && !st.twist.isFree()) {
        const Eigen::Vector2d swing = st.project(ref).swing;
        for (double t : {st.twist.min, st.twist.max})
            out->twistEnds.push_back(anglesOf(st.compose(SwingTwist{swing, t}), reference));
    }
}

} // namespace

LimitBoundary sampleLimitBoundary(const DofLimits &limits, JointType type, int samples,
                                  const Eigen::Vector3d &reference)
{
    LimitBoundary out;
    samples = std::max(samples, 2);
    const Eigen::Vector3d legal = limits.project(reference, type);
    switch (type) {
    case JointType::Fixed:
        break;
    case JointType::Hinge:
        sampleBox(limits, 1, samples, legal, &out);
        break;
    case JointType::Ball:
        if (limits.mode == LimitMode::SwingTwist)
            sampleSwingTwist(limits.swingTwist, samples, legal, &out);
        else
            sampleBox(limits, 3, samples, legal, &out);
        break;
    }
    return out;
}

} // namespace marionette
