#include "localtoworldjob.h"

#include "batchsincos.h"
#include "skeleton.h"
#include "targetclones.h"
#include "v4d.h"

#include <algorithm>
#include <cstring>

namespace marionette {

using kernel::load;
using kernel::store;
using kernel::V4d;

namespace detail {

/// Everything the FK kernel reads, as raw arrays (column-major 4×4 matrices).
struct FkArrays
{
    const int *parents;
    const double *restLocal; // 16 per joint, row 3 = (0, 0, 0, 1)
    const JointType *types;
    const double *axes;   // 3 per joint (unit for hinges)
    const double *angles; // 3 per joint, or nullptr for the rest pose
    const double *root;   // 16
    double *world;        // 16 per joint
    int count;
};

MARIONETTE_TARGET_CLONES
void forwardKinematicsKernel(const FkArrays &a)
{
    // Two passes per block of joints, so that the part that depends on the parent is as short as
    // possible: a chain of joints is latency-bound, not throughput-bound.
    //  1. L = T(offset)·R(rest)·R(pose) for every joint of the block (independent of each other),
    //     written into the joint's own world slot as scratch. The block's sin/cos come first from
    //     one vectorised call into stack buffers (no allocation).
    //  2. W = W_parent · L in place, parents first. When the parent is the previous joint (the
    //     usual case along a limb) its matrix is still in registers, which saves the
    //     store-to-load round trip on the critical path.
    const int *const parents = a.parents;
    const double *const restLocal = a.restLocal;
    const JointType *const types = a.types;
    const double *const axes = a.axes;
    const double *const angles = a.angles;
    double *const world = a.world;
    const int count = a.count;

    constexpr int kBlock = 32;
    double sinBuf[3 * kBlock];
    double cosBuf[3 * kBlock];

    V4d w0 = load(a.root), w1 = load(a.root + 4), w2 = load(a.root + 8), w3 = load(a.root + 12);
    int previous = -2; // index whose world matrix is in w0..w3 (-2: none)

    for (int begin = 0; begin < count; begin += kBlock) {
        const int end = std::min(count, begin + kBlock);
        if (angles)
            batchSinCos(angles + 3 * begin, sinBuf, cosBuf, 3 * (end - begin));

        for (int i = begin; i < end; ++i) {
            const double *l = restLocal + 16 * i;
            V4d m0 = load(l), m1 = load(l + 4), m2 = load(l + 8);
            const V4d m3 = load(l + 12);
            const JointType type = types[i];
            if (angles && type == JointType::Ball) {
                // R(rest) · Rz(z) · Ry(y) · Rx(x): three plane rotations of column pairs.
                const int k = 3 * (i - begin);
                const double sx = sinBuf[k], cx = cosBuf[k];
                const double sy = sinBuf[k + 1], cy = cosBuf[k + 1];
                const double sz = sinBuf[k + 2], cz = cosBuf[k + 2];
                const V4d z0 = m0 * cz + m1 * sz;
                const V4d z1 = m1 * cz - m0 * sz;
                const V4d y0 = z0 * cy - m2 * sy;
                const V4d y2 = z0 * sy + m2 * cy;
                m0 = y0;
                m1 = z1 * cx + y2 * sx;
                m2 = y2 * cx - z1 * sx;
            } else if (angles && type == JointType::Hinge) {
                // Rodrigues about the unit axis: R = c·I + s·[u]x + (1 - c)·u·uᵀ.
                const int k = 3 * (i - begin);
                const double s = sinBuf[k], c = cosBuf[k], t = 1.0 - c;
                const double *u = axes + 3 * i;
                const double x = u[0], y = u[1], z = u[2];
                const double r00 = t * x * x + c, r01 = t * x * y - s * z, r02 = t * x * z + s * y;
                const double r10 = t * x * y + s * z, r11 = t * y * y + c, r12 = t * y * z - s * x;
                const double r20 = t * x * z - s * y, r21 = t * y * z + s * x, r22 = t * z * z + c;
                const V4d c0 = m0 * r00 + m1 * r10 + m2 * r20;
                const V4d c1 = m0 * r01 + m1 * r11 + m2 * r21;
                const V4d c2 = m0 * r02 + m1 * r12 + m2 * r22;
                m0 = c0;
                m1 = c1;
                m2 = c2;
            }
            double *w = world + 16 * i;
            store(w, m0);
            store(w + 4, m1);
            store(w + 8, m2);
            store(w + 12, m3);
        }

        for (int i = begin; i < end; ++i) {
            const int parent = parents[i];
            if (parent != previous) {
                const double *p = parent < 0 ? a.root : world + 16 * parent;
                w0 = load(p);
                w1 = load(p + 4);
                w2 = load(p + 8);
                w3 = load(p + 12);
            }
            // W = W_parent · L, L affine (row 3 = 0 0 0 1).
            double *w = world + 16 * i;
            const double *l = w;
            const V4d n0 = w0 * l[0] + w1 * l[1] + w2 * l[2];
            const V4d n1 = w0 * l[4] + w1 * l[5] + w2 * l[6];
            const V4d n2 = w0 * l[8] + w1 * l[9] + w2 * l[10];
            const V4d n3 = w0 * l[12] + w1 * l[13] + w2 * l[14] + w3;
            store(w, n0);
            store(w + 4, n1);
            store(w + 8, n2);
            store(w + 12, n3);
            w0 = n0;
            w1 = n1;
            w2 = n2;
            w3 = n3;
            previous = i;
        }
    }
}

} // namespace detail

bool LocalToWorldJob::validate(std::string *error) const
{
    auto fail = [error](const char *message) {
        if (error)
            *error = message;
        return false;
    };
    if (!skeleton)
        return fail("LocalToWorldJob: no skeleton");
    const std::size_t count = static_cast<std::size_t>(skeleton->jointCount());
    if (!angles.empty() && angles.size() != count)
        return fail("LocalToWorldJob: angles must be empty (rest pose) or one per joint");
    if (world.size() != count)
        return fail("LocalToWorldJob: world must hold one matrix per joint");
    if (count > 0 && !world.data())
        return fail("LocalToWorldJob: world has no storage");
    return true;
}

bool LocalToWorldJob::run() const
{
    if (!validate())
        return false;
    // Eigen::Vector3d is three packed doubles and Matrix4d sixteen column-major doubles, so the
    // spans can be read as flat arrays (static_asserts guard the layout).
    static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double));
    static_assert(sizeof(Eigen::Matrix4d) == 16 * sizeof(double));
    const detail::FkArrays arrays{
        skeleton->parents().data(),
        skeleton->restLocalMatrices().empty() ? nullptr
                                              : skeleton->restLocalMatrices().front().data(),
        skeleton->types().data(),
        skeleton->axes().empty() ? nullptr : skeleton->axes().front().data(),
        angles.empty() ? nullptr : angles.front().data(),
        root.data(),
        world.empty() ? nullptr : world.front().data(),
        skeleton->jointCount()};
    detail::forwardKinematicsKernel(arrays);
    return true;
}

bool computeInverseBindMatrices(const Skeleton &skeleton, std::span<Eigen::Matrix4d> out,
                                std::string *error)
{
    LocalToWorldJob job;
    job.skeleton = &skeleton;
    job.world = out;
    if (!job.validate(error))
        return false;
    job.run();
    // The rest-pose world matrices are rigid (rotations and translations only), so the inverse is
    // [Rᵀ, -Rᵀ·t]: exact and cheaper than a general 4×4 inverse.
    for (Eigen::Matrix4d &m : out) {
        const Eigen::Matrix3d rt = m.topLeftCorner<3, 3>().transpose();
        const Eigen::Vector3d t = m.topRightCorner<3, 1>();
        m.topLeftCorner<3, 3>() = rt;
        m.topRightCorner<3, 1>() = -rt * t;
        m.row(3) << 0.0, 0.0, 0.0, 1.0;
    }
    return true;
}

} // namespace marionette
