#include "autoweightsparallel.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace marionette {

void autoWeightsParallelFor(int count, int threads, const std::function<void(int)> &work,
                            const std::function<void(int)> &onProgress,
                            const std::atomic<bool> *stop)
{
    std::atomic<int> next{0};
    std::atomic<int> done{0};
    const auto stopped = [stop] { return stop && stop->load(std::memory_order_relaxed); };
    const auto loop = [&](bool caller) {
        for (;;) {
            if (stopped())
                return;
            const int i = next.fetch_add(1, std::memory_order_relaxed);
            if (i >= count)
                return;
            work(i);
            const int finished = done.fetch_add(1, std::memory_order_acq_rel) + 1;
            if (caller && onProgress)
                onProgress(finished);
        }
    };
    std::vector<std::thread> workers;
    const int helpers = std::clamp(threads, 1, std::max(1, count)) - 1;
    workers.reserve(helpers);
    for (int t = 0; t < helpers; ++t)
        workers.emplace_back(loop, false);
    loop(true);
    for (std::thread &w : workers)
        w.join();
    if (onProgress && !stopped())
        onProgress(done.load());
}

int autoWeightsThreadCount(int requested)
{
    if (requested > 0)
        return requested;
    return std::max(1u, std::thread::hardware_concurrency());
}

} // namespace marionette
