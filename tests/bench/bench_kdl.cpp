// Reference figures from Orocos KDL (when it is installed): its recursive chain FK solver over
// ball joints built as three RotZ/RotY/RotX segments each, the same work as BM_LocalToWorld.

#ifdef MARIONETTE_BENCH_HAVE_KDL

#include "benchutil.h"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/jntarray.hpp>

namespace {

void BM_KdlChainFk(benchmark::State &state)
{
    const int joints = static_cast<int>(state.range(0));
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> off(-0.1, 0.1), rot(-0.3, 0.3);
    KDL::Chain chain;
    for (int i = 0; i < joints; ++i) {
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed),
                                      KDL::Frame(KDL::Rotation::RPY(rot(rng), rot(rng), rot(rng)),
                                                 KDL::Vector(off(rng), off(rng), off(rng)))));
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ)));
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotY)));
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotX)));
    }
    KDL::JntArray q(chain.getNrOfJoints());
    std::uniform_real_distribution<double> a(-3.1, 3.1);
    for (unsigned i = 0; i < q.rows(); ++i)
        q(i) = a(rng);
    KDL::ChainFkSolverPos_recursive solver(chain);
    std::vector<KDL::Frame> frames(chain.getNrOfSegments());
    for (auto _ : state) {
        solver.JntToCart(q, frames);
        benchmark::DoNotOptimize(frames.data());
        benchmark::ClobberMemory();
    }
    benchsupport::setTimePerItem(state, "per_joint", joints);
}
BENCHMARK(BM_KdlChainFk)->Arg(18);

} // namespace

#endif
