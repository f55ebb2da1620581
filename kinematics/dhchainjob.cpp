#include "dhchainjob.h"

#include "batchsincos.h"
#include "targetclones.h"
#include "v4d.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace marionette {

using kernel::load;
using kernel::store;
using kernel::V4d;

namespace detail {

struct DhArrays
{
    const DhLink *links;
    const double *q;      // or nullptr
    double *linkMatrices; // 16 per link, or nullptr
    double *cumulative;   // 16 per link, or nullptr
    double *transform;    // 16, or nullptr
    std::size_t count;
};

MARIONETTE_TARGET_CLONES
void dhChainKernel(const DhArrays &a)
{
    // θ and α of a block of links go through one vectorised sin/cos call (stack buffers).
    constexpr std::size_t kBlock = 32;
    double angle[2 * kBlock], sn[2 * kBlock], cs[2 * kBlock];
    V4d t0 = {1, 0, 0, 0}, t1 = {0, 1, 0, 0}, t2 = {0, 0, 1, 0}, t3 = {0, 0, 0, 1};
    for (std::size_t begin = 0; begin < a.count; begin += kBlock) {
        const std::size_t end = std::min(a.count, begin + kBlock);
        for (std::size_t i = begin; i < end; ++i) {
            const DhLink &l = a.links[i];
            const double q = a.q ? a.q[i] : 0.0;
            angle[2 * (i - begin)] = l.type == DhJointType::Revolute ? l.theta + q : l.theta;
            angle[2 * (i - begin) + 1] = l.alpha;
        }
        batchSinCos(angle, sn, cs, 2 * (end - begin));
        for (std::size_t i = begin; i < end; ++i) {
            const DhLink &l = a.links[i];
            const double q = a.q ? a.q[i] : 0.0;
            const double st = sn[2 * (i - begin)], ct = cs[2 * (i - begin)];
            const double sa = sn[2 * (i - begin) + 1], ca = cs[2 * (i - begin) + 1];
            const double d = l.type == DhJointType::Prismatic ? l.d + q : l.d;
            // Columns of the paper's A_i.
            const V4d a0 = {ct, st, 0.0, 0.0};
            const V4d a1 = {-st * ca, ct * ca, sa, 0.0};
            const V4d a2 = {st * sa, -ct * sa, ca, 0.0};
            const V4d a3 = {l.a * ct, l.a * st, d, 1.0};
            if (a.linkMatrices) {
                double *m = a.linkMatrices + 16 * i;
                store(m, a0);
                store(m + 4, a1);
                store(m + 8, a2);
                store(m + 12, a3);
            }
            // T ← T · A_i, written out for an affine A_i (its row 3 is 0 0 0 1).
            const V4d n0 = t0 * ct + t1 * st;
            const V4d n1 = t0 * (-st * ca) + t1 * (ct * ca) + t2 * sa;
            const V4d n2 = t0 * (st * sa) + t1 * (-ct * sa) + t2 * ca;
            const V4d n3 = t0 * (l.a * ct) + t1 * (l.a * st) + t2 * d + t3;
            t0 = n0;
            t1 = n1;
            t2 = n2;
            t3 = n3;
            if (a.cumulative) {
                double *m = a.cumulative + 16 * i;
                store(m, t0);
                store(m + 4, t1);
                store(m + 8, t2);
                store(m + 12, t3);
            }
        }
    }
    if (a.transform) {
        store(a.transform, t0);
        store(a.transform + 4, t1);
        store(a.transform + 8, t2);
        store(a.transform + 12, t3);
    }
}

} // namespace detail

bool DhChainJob::validate(std::string *error) const
{
    auto fail = [error](const char *message) {
        if (error)
            *error = message;
        return false;
    };
    if (!q.empty() && q.size() != links.size())
        return fail("DhChainJob: q must be empty or hold one value per link");
    if (!linkMatrices.empty() && linkMatrices.size() != links.size())
        return fail("DhChainJob: linkMatrices must be empty or hold one matrix per link");
    if (!cumulative.empty() && cumulative.size() != links.size())
        return fail("DhChainJob: cumulative must be empty or hold one matrix per link");
    if (!transform && linkMatrices.empty() && cumulative.empty())
        return fail("DhChainJob: no output");
    for (const DhLink &l : links) {
        if (!std::isfinite(l.theta) || !std::isfinite(l.d) || !std::isfinite(l.a) ||
            !std::isfinite(l.alpha))
            return fail("DhChainJob: a link parameter is not finite");
    }
    return true;
}

bool DhChainJob::run() const
{
    if (!validate())
        return false;
    const detail::DhArrays arrays{links.data(),
                                  q.empty() ? nullptr : q.data(),
                                  linkMatrices.empty() ? nullptr : linkMatrices.front().data(),
                                  cumulative.empty() ? nullptr : cumulative.front().data(),
                                  transform ? transform->data() : nullptr,
                                  links.size()};
    detail::dhChainKernel(arrays);
    return true;
}

} // namespace marionette
