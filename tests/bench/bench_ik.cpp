// Inverse kinematics on the 7-joint human arm of tests/kinematics/humanarm.h (clavicle to
// finger, with limits). Target: BM_IkSolve/7 ≤ 50 µs.
//  - BM_IkSolve/7: from the rest pose to a random reachable target (where a random legal pose
//    puts the fingertip): the cold solve the CLI does.
//  - BM_IkSolveSwingTwist/7: the same with the shoulder limited by swing-twist.
//  - BM_IkDragStep/7: the warm start of a drag: the target moves 1 cm from where the last
//    solve left the fingertip.

#include "kinematics/ikdata.h"
#include "kinematics/ikjob.h"
#include "kinematics/localtoworldjob.h"
#include "kinematics/randompose.h"

#include "../kinematics/humanarm.h"
#include "benchutil.h"

#include <random>

namespace {

using namespace marionette;

struct ArmCase
{
    Skeleton skeleton;
    int fingertip = -1;
    int clavicle = -1;
    std::vector<Eigen::Vector3d> targets;
};

ArmCase armCase(bool swingTwist, int targets)
{
    ArmCase c{*Skeleton::build(testsupport::humanArm(swingTwist), nullptr), -1, -1, {}};
    c.fingertip = c.skeleton.indexOf("fingertip");
    c.clavicle = c.skeleton.indexOf("clavicle");
    RandomPose random(17);
    std::vector<Eigen::Matrix4d> world(c.skeleton.jointCount());
    for (int i = 0; i < targets; ++i) {
        Pose p = random.generate(c.skeleton);
        p.angles[0].setZero(); // the chest is not in the chain
        LocalToWorldJob fk;
        fk.skeleton = &c.skeleton;
        fk.angles = p.angles;
        fk.world = world;
        fk.run();
        c.targets.push_back(world[c.fingertip].topRightCorner<3, 1>());
    }
    return c;
}

void solveFromRest(benchmark::State &state, bool swingTwist)
{
    const ArmCase c = armCase(swingTwist, 256);
    IkData data(c.skeleton);
    std::vector<Eigen::Vector3d> angles(c.skeleton.jointCount());
    IkJob job;
    job.skeleton = &c.skeleton;
    job.endEffector = c.fingertip;
    job.chainRoot = c.clavicle;
    job.data = &data;
    job.angles = angles;
    job.maxIterations = 300;
    std::size_t i = 0;
    double iterations = 0, failures = 0, solves = 0;
    for (auto _ : state) {
        std::fill(angles.begin(), angles.end(), Eigen::Vector3d::Zero());
        job.target = c.targets[i++ % c.targets.size()];
        job.run();
        iterations += job.result.iterations;
        failures += job.result.error > 1e-3 ? 1 : 0;
        ++solves;
        benchmark::DoNotOptimize(angles.data());
    }
    state.counters["iterations"] = iterations / solves;
    state.counters["over_1mm"] = failures / solves;
}

void BM_IkSolve(benchmark::State &state)
{
    solveFromRest(state, false);
}
BENCHMARK(BM_IkSolve)->Arg(7)->Unit(benchmark::kMicrosecond);

void BM_IkSolveSwingTwist(benchmark::State &state)
{
    solveFromRest(state, true);
}
BENCHMARK(BM_IkSolveSwingTwist)->Arg(7)->Unit(benchmark::kMicrosecond);

void BM_IkDragStep(benchmark::State &state)
{
    const ArmCase c = armCase(false, 1);
    IkData data(c.skeleton);
    std::vector<Eigen::Vector3d> angles(c.skeleton.jointCount(), Eigen::Vector3d::Zero());
    IkJob job;
    job.skeleton = &c.skeleton;
    job.endEffector = c.fingertip;
    job.chainRoot = c.clavicle;
    job.data = &data;
    job.angles = angles;
    job.target = c.targets[0];
    job.maxIterations = 300;
    job.run();
    std::mt19937_64 rng(5);
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::Vector3d target = job.target;
    for (auto _ : state) {
        // A 1 cm move, kept inside a 0.6 m ball around the shoulder so it stays reachable.
        Eigen::Vector3d move(n(rng), n(rng), n(rng));
        target += 0.01 * move.normalized();
        const Eigen::Vector3d centre(0.18, 1.47, 0.01);
        if ((target - centre).norm() > 0.6)
            target = centre + 0.6 * (target - centre).normalized();
        job.target = target;
        job.run();
        benchmark::DoNotOptimize(angles.data());
    }
}
BENCHMARK(BM_IkDragStep)->Arg(7)->Unit(benchmark::kMicrosecond);

} // namespace
