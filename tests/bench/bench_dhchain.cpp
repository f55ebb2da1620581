// A DH chain product T = A_1…A_n with joint values (the paper's chain rule).

#include "kinematics/dhchainjob.h"

#include "benchutil.h"

namespace {

void BM_DhChain(benchmark::State &state)
{
    const int n = static_cast<int>(state.range(0));
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi),
        len(-0.2, 0.2);
    std::vector<marionette::DhLink> links(n);
    std::vector<double> q(n);
    for (int i = 0; i < n; ++i) {
        links[i] = {angle(rng), len(rng), len(rng), angle(rng), marionette::DhJointType::Revolute};
        q[i] = angle(rng);
    }
    Eigen::Matrix4d t;
    marionette::DhChainJob job;
    job.links = links;
    job.q = q;
    job.transform = &t;
    for (auto _ : state) {
        job.run();
        benchmark::DoNotOptimize(t.data());
        benchmark::ClobberMemory();
    }
    benchsupport::setTimePerItem(state, "per_link", n);
}
BENCHMARK(BM_DhChain)->Arg(42);

} // namespace
