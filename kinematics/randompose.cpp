#include "randompose.h"

#include "rotation.h"
#include "skeleton.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace marionette {

namespace {

constexpr double kPi = std::numbers::pi;

/// The range a draw covers: free axes one turn.
void drawRange(const AxisLimit &limit, double *lo, double *hi)
{
    *lo = limit.isFree() ? -kPi : limit.min;
    *hi = limit.isFree() ? kPi : limit.max;
}

/// Whether a swing vector lies in the region (a zero half-angle admits no swing that way).
bool insideSwingRegion(const SwingTwistLimit &st, const Eigen::Vector2d &swing)
{
    const Eigen::Vector2d semiAxes = st.quadrantSemiAxes(swing);
    double f = 0.0;
    for (int k = 0; k < 2; ++k) {
        if (swing[k] == 0.0)
            continue;
        if (!(semiAxes[k] > 0.0))
            return false;
        const double r = swing[k] / semiAxes[k];
        f += r * r;
    }
    return f <= 1.0;
}

} // namespace

RandomPose::RandomPose(std::uint64_t seed) : m_engine(seed) {}

double RandomPose::uniform(double lo, double hi)
{
    // std::uniform_real_distribution's algorithm is implementation-defined; the top 53 bits
    // of one draw give a portable uniform double in [0, 1).
    const double u = static_cast<double>(m_engine() >> 11) * 0x1.0p-53;
    // Rounding may land one ulp past hi; the result must stay within the limits.
    return std::min(hi, lo + (hi - lo) * u);
}

Eigen::Vector3d RandomPose::swingTwistAngles(const DofLimits &limits)
{
    const SwingTwistLimit &st = limits.swingTwist;
    SwingTwist parts;
    if (st.twistLocked) {
        parts.twist = st.twist.lockValue();
    } else {
        double lo, hi;
        drawRange(st.twist, &lo, &hi);
        parts.twist = uniform(std::max(lo, -kPi), std::min(hi, kPi));
    }
    if (!st.swingLocked) {
        const double maxAngle = *std::max_element(st.swing.begin(), st.swing.end());
        // Uniform directions on the cap θ ≤ maxAngle: cos θ uniform, azimuth uniform. A region
        // of zero area (half-angles of 0) never accepts; after many tries the last draw is
        // projected into it instead (the region has no area to be uniform over).
        const double cosMax = std::cos(maxAngle);
        constexpr int kTries = 1000;
        for (int i = 0; i < kTries; ++i) {
            const double theta = std::acos(std::clamp(uniform(cosMax, 1.0), -1.0, 1.0));
            const double phi = uniform(0.0, 2.0 * kPi);
            parts.swing = {theta * std::cos(phi), theta * std::sin(phi)};
            if (insideSwingRegion(st, parts.swing))
                break;
            if (i + 1 == kTries)
                parts = st.project(parts);
        }
    }
    const Eigen::Matrix3d r = st.compose(parts).toRotationMatrix();
    // The Euler solution nearest the rest pose; projecting it only removes rounding.
    const std::array<Eigen::Vector3d, 2> solutions = ballAngleSolutions(r);
    const Eigen::Vector3d &a =
        solutions[0].squaredNorm() <= solutions[1].squaredNorm() ? solutions[0] : solutions[1];
    return limits.project(a, JointType::Ball);
}

Eigen::Vector3d RandomPose::jointAngles(const DofLimits &limits, JointType type)
{
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    if (type == JointType::Ball && limits.mode == LimitMode::SwingTwist)
        return swingTwistAngles(limits);
    const int dofs = degreesOfFreedom(type);
    for (int k = 0; k < dofs; ++k) {
        const AxisLimit &limit = limits.axis[k];
        if (limits.locked[k]) {
            a[k] = limit.lockValue();
            continue;
        }
        double lo, hi;
        drawRange(limit, &lo, &hi);
        a[k] = uniform(lo, hi);
    }
    return a;
}

void RandomPose::generate(const Skeleton &skeleton, std::span<Eigen::Vector3d> angles)
{
    const int count = std::min<int>(skeleton.jointCount(), static_cast<int>(angles.size()));
    for (int i = 0; i < count; ++i)
        angles[i] = jointAngles(skeleton.limits()[i], skeleton.types()[i]);
}

void RandomPose::generate(const Skeleton &skeleton, std::span<const int> joints,
                          std::span<Eigen::Vector3d> angles)
{
    for (int j : joints) {
        if (j >= 0 && j < skeleton.jointCount() && j < static_cast<int>(angles.size()))
            angles[j] = jointAngles(skeleton.limits()[j], skeleton.types()[j]);
    }
}

Pose RandomPose::generate(const Skeleton &skeleton)
{
    Pose pose = Pose::rest(skeleton);
    generate(skeleton, pose.angles);
    return pose;
}

} // namespace marionette
