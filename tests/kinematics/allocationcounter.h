#pragma once

// Counts calls of the global operator new, to check that a job's run() does not allocate.
// Include in exactly one file per test executable (it defines the replacement operators).
// Eigen's dynamic matrices allocate with malloc, not new, so jobs avoid dynamic Eigen types in
// run() altogether; std containers and std::thread go through operator new and are caught here.

#include <atomic>
#include <cstdlib>
#include <new>

namespace testsupport {
inline std::atomic<long> g_allocations{0};

/// Number of operator new calls while `f` runs.
template <typename F> long allocationsDuring(F &&f)
{
    const long before = g_allocations.load();
    f();
    return g_allocations.load() - before;
}
} // namespace testsupport

void *operator new(std::size_t size)
{
    ++testsupport::g_allocations;
    if (void *p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}

void *operator new[](std::size_t size)
{
    return operator new(size);
}

void operator delete(void *p) noexcept
{
    std::free(p);
}

void operator delete[](void *p) noexcept
{
    std::free(p);
}

void operator delete(void *p, std::size_t) noexcept
{
    std::free(p);
}

void operator delete[](void *p, std::size_t) noexcept
{
    std::free(p);
}
