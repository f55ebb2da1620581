#pragma once

#include <atomic>
#include <functional>

namespace marionette {

/// Runs work(i) for every i in [0, count) on `threads` threads, the calling one included (plain
/// std::thread: the model library has no thread pool of its own). Items are handed out in order;
/// after each item the calling thread finishes it runs onProgress(done) with the number of items
/// finished so far by all threads, so progress is only ever reported from the calling thread.
/// No new item starts once *stop is true. work must be safe to run concurrently.
void autoWeightsParallelFor(int count, int threads, const std::function<void(int)> &work,
                            const std::function<void(int)> &onProgress,
                            const std::atomic<bool> *stop);

/// The number of threads to use when the caller asked for `requested` (0: one per core).
int autoWeightsThreadCount(int requested);

} // namespace marionette
