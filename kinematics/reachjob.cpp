#include "reachjob.h"

#include "batchsincos.h"
#include "kinematicchain.h"
#include "localtoworldjob.h"
#include "pose.h"
#include "randompose.h"
#include "skeleton.h"

namespace marionette {

bool ReachJob::validate(std::string *error) const
{
    auto fail = [error](const char *message) {
        if (error)
            *error = message;
        return false;
    };
    if (!skeleton)
        return fail("ReachJob: no skeleton");
    const std::size_t count = static_cast<std::size_t>(skeleton->jointCount());
    if (angles.size() != count || world.size() != count || chain.size() != count)
        return fail("ReachJob: angles, world and chain must hold one entry per joint");
    if (endEffector < 0 || endEffector >= skeleton->jointCount())
        return fail("ReachJob: end effector index out of range");
    if (chainRoot < -1 || chainRoot >= skeleton->jointCount())
        return fail("ReachJob: chain root index out of range");
    if (chainRoot >= 0 && !isAncestorOrSelf(*skeleton, chainRoot, endEffector))
        return fail("ReachJob: chain root is not an ancestor of the end effector");
    if (chainLength < 0)
        return fail("ReachJob: chainLength is negative");
    for (int p : pinned) {
        if (p < 0 || p >= skeleton->jointCount())
            return fail("ReachJob: pinned joint index out of range");
    }
    if (!effectorOffset.allFinite() || !root.allFinite())
        return fail("ReachJob: effector offset and root must be finite");
    for (const Eigen::Vector3d &a : angles) {
        if (!a.allFinite())
            return fail("ReachJob: angles must be finite");
    }
    return true;
}

bool ReachJob::run() const
{
    if (!validate())
        return false;
    const Skeleton &s = *skeleton;
    LocalToWorldJob fk;
    fk.skeleton = &s;
    fk.angles = angles;
    fk.root = root;
    fk.world = world;
    fk.run();

    ChainSelection selection{endEffector, chainRoot, chainLength, pinned};
    const int n = buildMovingChain(s, selection, chain);
    const bool effectorMoves = !effectorOffset.isZero(0.0);
    // The chain's top hangs from a joint (or the root) that does not move between samples.
    const int top = chain[0];
    const Eigen::Matrix4d base = s.parent(top) < 0 ? root : world[s.parent(top)];
    RandomPose random(seed);
    // Chains of up to kMaxChain joints take the fast path: the sample's sines and cosines in one
    // batchSinCos() call and 3×3 rotations built from them (the FK kernel's closed forms),
    // instead of std::sin/std::cos and 4×4 products per joint (3× faster on the arm bench).
    constexpr int kMaxChain = 64;
    if (n > kMaxChain) {
        for (Eigen::Vector3d &point : points) {
            Eigen::Matrix4d w = base;
            for (int c = 0; c < n; ++c) {
                const int j = chain[c];
                if (j != endEffector || effectorMoves)
                    angles[j] = random.jointAngles(s.limits()[j], s.types()[j]);
                w = w * localMatrix(s, j, angles[j]);
            }
            point = w.topLeftCorner<3, 3>() * effectorOffset + w.topRightCorner<3, 1>();
        }
        return true;
    }
    double x[3 * kMaxChain], sines[3 * kMaxChain], cosines[3 * kMaxChain];
    const Eigen::Matrix3d baseRotation = base.topLeftCorner<3, 3>();
    const Eigen::Vector3d baseTranslation = base.topRightCorner<3, 1>();
    for (Eigen::Vector3d &point : points) {
        for (int c = 0; c < n; ++c) {
            const int j = chain[c];
            if (j != endEffector || effectorMoves)
                angles[j] = random.jointAngles(s.limits()[j], s.types()[j]);
            x[3 * c] = angles[j].x();
            x[3 * c + 1] = angles[j].y();
            x[3 * c + 2] = angles[j].z();
        }
        batchSinCos(x, sines, cosines, 3 * std::size_t(n));
        Eigen::Matrix3d r = baseRotation;
        Eigen::Vector3d t = baseTranslation;
        for (int c = 0; c < n; ++c) {
            const int j = chain[c];
            const Eigen::Matrix4d &rest = s.restLocalMatrices()[j];
            t += r * rest.topRightCorner<3, 1>();
            r = r * rest.topLeftCorner<3, 3>();
            const double *sn = sines + 3 * c, *cs = cosines + 3 * c;
            switch (s.types()[j]) {
            case JointType::Ball: {
                // Rz·Ry·Rx, as ballRotation().
                const double sx = sn[0], cx = cs[0], sy = sn[1], cy = cs[1], sz = sn[2], cz = cs[2];
                Eigen::Matrix3d p;
                p << cy * cz, sx * sy * cz - cx * sz, cx * sy * cz + sx * sz, //
                    cy * sz, sx * sy * sz + cx * cz, cx * sy * sz - sx * cz,  //
                    -sy, sx * cy, cx * cy;
                r = r * p;
                break;
            }
            case JointType::Hinge: {
                // Rodrigues about the unit axis, as axisAngleRotation().
                const Eigen::Vector3d &u = s.axes()[j];
                const double sa = sn[0], ca = cs[0], k = 1.0 - ca;
                Eigen::Matrix3d p;
                p << k * u.x() * u.x() + ca, k * u.x() * u.y() - sa * u.z(),
                    k * u.x() * u.z() + sa * u.y(), //
                    k * u.x() * u.y() + sa * u.z(), k * u.y() * u.y() + ca,
                    k * u.y() * u.z() - sa * u.x(), //
                    k * u.x() * u.z() - sa * u.y(), k * u.y() * u.z() + sa * u.x(),
                    k * u.z() * u.z() + ca;
                r = r * p;
                break;
            }
            case JointType::Fixed:
                break;
            }
        }
        point = r * effectorOffset + t;
    }
    return true;
}

} // namespace marionette
