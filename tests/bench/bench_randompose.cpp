// Random poses within limits and the reach envelope (the seed paper's "random simulation" and
// ergonomics reach).
//  - BM_RandomPose/71: a whole random pose of the H-Anim LOA 2 skeleton size (71 ball joints,
//    Euler-box limits of ±60°, every fifth joint swing-twist).
//  - BM_ReachSamples/100000: 100,000 fingertip positions of the 7-joint arm of
//    tests/kinematics/humanarm.h (target: well under 0.1 s).

#include "kinematics/randompose.h"
#include "kinematics/reachjob.h"

#include "../kinematics/humanarm.h"
#include "benchutil.h"

namespace {

using namespace marionette;

void BM_RandomPose(benchmark::State &state)
{
    const int joints = static_cast<int>(state.range(0));
    SkeletonDescription d = benchsupport::ballSkeleton(joints);
    for (int i = 0; i < joints; ++i) {
        DofLimits &l = d.joints[i].limits;
        for (AxisLimit &a : l.axis)
            a = testsupport::degreeRange(-60, 60);
        if (i % 5 == 4) {
            l.mode = LimitMode::SwingTwist;
            l.swingTwist = SwingTwistLimit::aroundAxis({0, 1, 0});
            l.swingTwist.twist = testsupport::degreeRange(-45, 45);
            l.swingTwist.swing = {1.2, 0.8, 0.6, 1.0};
        }
    }
    const auto skeleton = Skeleton::build(d, nullptr);
    std::vector<Eigen::Vector3d> angles(joints);
    RandomPose random(3);
    for (auto _ : state) {
        random.generate(*skeleton, angles);
        benchmark::DoNotOptimize(angles.data());
    }
    benchsupport::setTimePerItem(state, "per_joint", joints);
}
BENCHMARK(BM_RandomPose)->Arg(71);

void BM_ReachSamples(benchmark::State &state)
{
    const auto skeleton = Skeleton::build(testsupport::humanArm(), nullptr);
    const int n = skeleton->jointCount();
    std::vector<Eigen::Vector3d> angles(n, Eigen::Vector3d::Zero());
    std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(state.range(0)));
    std::vector<Eigen::Matrix4d> world(n);
    std::vector<int> chain(n);
    ReachJob job;
    job.skeleton = &*skeleton;
    job.endEffector = skeleton->indexOf("fingertip");
    job.chainLength = 7;
    job.angles = angles;
    job.world = world;
    job.chain = chain;
    job.points = points;
    for (auto _ : state) {
        job.run();
        benchmark::DoNotOptimize(points.data());
    }
    benchsupport::setTimePerItem(state, "per_sample", double(state.range(0)));
}
BENCHMARK(BM_ReachSamples)->Arg(100000)->Unit(benchmark::kMillisecond);

} // namespace
