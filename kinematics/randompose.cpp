#include "randompose.h"

#include "skeleton.h"

#include <algorithm>
#include <numbers>

namespace marionette {

RandomPose::RandomPose(std::uint64_t seed) : m_engine(seed) {}

double RandomPose::uniform(double lo, double hi)
{
    // std::uniform_real_distribution's algorithm is implementation-defined; the top 53 bits
    // of one draw give a portable uniform double in [0, 1).
    const double u = static_cast<double>(m_engine() >> 11) * 0x1.0p-53;
    // Rounding may land one ulp past hi; the result must stay within the limits.
    return std::min(hi, lo + (hi - lo) * u);
}

void RandomPose::generate(const Skeleton &skeleton, std::span<Eigen::Vector3d> angles)
{
    const int count = std::min<int>(skeleton.jointCount(), static_cast<int>(angles.size()));
    for (int i = 0; i < count; ++i) {
        const int dofs = degreesOfFreedom(skeleton.types()[i]);
        Eigen::Vector3d a = Eigen::Vector3d::Zero();
        for (int k = 0; k < dofs; ++k) {
            const AxisLimit &limit = skeleton.limits()[i].axis[k];
            const double lo = limit.isFree() ? -std::numbers::pi : limit.min;
            const double hi = limit.isFree() ? std::numbers::pi : limit.max;
            a[k] = uniform(lo, hi);
        }
        angles[i] = a;
    }
}

Pose RandomPose::generate(const Skeleton &skeleton)
{
    Pose pose = Pose::rest(skeleton);
    generate(skeleton, pose.angles);
    return pose;
}

} // namespace marionette
