#include "influenceedit.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace marionette {
namespace {

// A weight a bit below zero or above one left over by float sums is still "full" or "empty".
constexpr double kFullEpsilon = 1e-6;

struct Slot
{
    JointId joint;
    double weight = 0.0;
    bool locked = false;
    bool pinned = false;
};

// One vertex's influences while an edit works on them: the 4 slots, plus room for joints on
// their way in (pinned joints; smoothing candidates need the wide one) before the four-slot
// budget is enforced. Small by default: the brush builds one per painted vertex, and every
// element is initialised.
template <int Capacity> struct WorkT
{
    static constexpr int kCapacity = Capacity;
    Slot items[kCapacity];
    int n = 0;

    int find(JointId joint) const
    {
        for (int i = 0; i < n; ++i)
            if (items[i].joint == joint)
                return i;
        return -1;
    }
    void erase(int i)
    {
        for (int k = i + 1; k < n; ++k)
            items[k - 1] = items[k];
        --n;
    }
    bool append(const Slot &slot)
    {
        if (n == kCapacity)
            return false;
        items[n++] = slot;
        return true;
    }
    template <typename Pred> void eraseIf(Pred pred)
    {
        int kept = 0;
        for (int i = 0; i < n; ++i)
            if (!pred(items[i]))
                items[kept++] = items[i];
        n = kept;
    }
};
using Work = WorkT<8>;
using WideWork = WorkT<64>;

JointId tieKey(JointId joint, const JointTable &joints, MirrorRole role)
{
    return role == MirrorRole::NegativeSide ? joints.mirrored(joint) : joint;
}

// True when `a` sorts before `b`: the stronger first, equal weights by (mirrored) joint id.
bool sortsBefore(const Slot &a, const Slot &b, const JointTable &joints, MirrorRole role)
{
    if (a.weight != b.weight)
        return a.weight > b.weight;
    return tieKey(a.joint, joints, role) < tieKey(b.joint, joints, role);
}

template <typename W> void load(W &work, const SkinInfluences &influences, const JointTable &joints)
{
    work.n = 0;
    const int count = influences.count();
    for (int i = 0; i < count; ++i)
        work.append(Slot{influences.joints[i], double(influences.weights[i]),
                         joints.isLocked(influences.joints[i]), false});
}

// The unlocked, unpinned slot that sorts last (the one the four-slot budget drops), or -1.
template <typename W> int weakestFree(const W &work, const JointTable &joints, MirrorRole role)
{
    int weakest = -1;
    for (int i = 0; i < work.n; ++i) {
        const Slot &s = work.items[i];
        if (s.locked || s.pinned)
            continue;
        if (weakest < 0 || sortsBefore(work.items[weakest], s, joints, role))
            weakest = i;
    }
    return weakest;
}

// The slot of `joint`'s l_/r_ partner when it is there with exactly the same weight and as free
// to change (a balanced pair on a centre vertex), or -1.
template <typename W> int balancedPartner(const W &work, int i, const JointTable &joints)
{
    const Slot &s = work.items[i];
    const JointId partner = joints.partner(s.joint);
    const int k = partner.isValid() ? work.find(partner) : -1;
    if (k < 0)
        return -1;
    const Slot &p = work.items[k];
    return p.weight == s.weight && p.locked == s.locked && p.pinned == s.pinned ? k : -1;
}

template <typename W>
bool enforceBudget(W &work, int maxInfluences, const JointTable &joints, MirrorRole role)
{
    while (work.n > maxInfluences) {
        const int weakest = weakestFree(work, joints, role);
        if (weakest < 0)
            return false;
        const int partner =
            role == MirrorRole::Centre ? balancedPartner(work, weakest, joints) : -1;
        if (partner >= 0) {
            // A centre vertex loses a balanced l_/r_ pair together, or it would stop mirroring.
            work.erase(std::max(weakest, partner));
            work.erase(std::min(weakest, partner));
        } else {
            work.erase(weakest);
        }
    }
    return true;
}

// Rescales the unlocked weights so that the vertex sums to 1 (see setJointWeights() for the
// two modes). False when the locks leave no way to do it.
template <typename W> bool fill(W &work, bool keepPinned)
{
    double locked = 0.0, pinned = 0.0, other = 0.0;
    for (int i = 0; i < work.n; ++i) {
        const Slot &s = work.items[i];
        (s.locked ? locked : s.pinned ? pinned : other) += s.weight;
    }
    const double available = 1.0 - locked;
    if (available < -kFullEpsilon)
        return false; // locked weights above 1: damaged data the locks forbid repairing
    if (available <= kFullEpsilon) {
        if (pinned > 0.0 || other > 0.0)
            return false;
        return true;
    }
    double pinnedScale = 1.0, otherScale = 1.0;
    if (keepPinned) {
        if (pinned >= available) {
            pinnedScale = available / pinned;
            otherScale = 0.0;
        } else if (other > 0.0) {
            otherScale = (available - pinned) / other;
        } else if (pinned > 0.0) {
            pinnedScale = available / pinned; // nothing else can take the rest (Blender's way)
        } else {
            return false;
        }
    } else {
        const double unlocked = pinned + other;
        if (unlocked > 0.0) {
            pinnedScale = otherScale = available / unlocked;
        } else if (locked > 0.0) {
            return false;
        }
        // else: nothing left at all, the vertex becomes empty.
    }
    for (int i = 0; i < work.n; ++i) {
        Slot &s = work.items[i];
        if (!s.locked)
            s.weight *= s.pinned ? pinnedScale : otherScale;
    }
    return true;
}

// The items as SkinInfluences: zero weights dropped, canonical order (weight, then joint id).
// Locked weights come back exactly as they were loaded (float -> double -> float).
/// The work as stored influences, in the slot order the vertex had (`previous`): MilkShape's
/// influence order is part of a file, so a vertex whose weights an edit leaves as they were is
/// left exactly as it was, and a changed one keeps its remaining joints where they were. Joints
/// new to the vertex follow, strongest first (then by joint id). Without `previous`, the work's
/// own order is kept.
template <typename W> SkinInfluences store(const W &work, const SkinInfluences *previous)
{
    std::pair<JointId, float> items[SkinInfluences::kMaxInfluences];
    int rank[SkinInfluences::kMaxInfluences];
    int n = 0;
    for (int i = 0; i < work.n && n < SkinInfluences::kMaxInfluences; ++i) {
        const float w = float(work.items[i].weight);
        if (!(w > 0.0f))
            continue;
        int r = previous ? SkinInfluences::kMaxInfluences : n;
        for (int k = 0; previous && k < previous->count(); ++k)
            if (previous->joints[k] == work.items[i].joint)
                r = k;
        rank[n] = r;
        items[n++] = {work.items[i].joint, w};
    }
    const auto before = [&](int a, int b) {
        if (rank[a] != rank[b])
            return rank[a] < rank[b];
        if (items[a].second != items[b].second)
            return items[a].second > items[b].second;
        return items[a].first < items[b].first;
    };
    // Insertion sort: at most four items (std::sort trips GCC's array-bounds analysis here).
    for (int i = 1; i < n; ++i)
        for (int k = i; k > 0 && before(k, k - 1); --k) {
            std::swap(items[k], items[k - 1]);
            std::swap(rank[k], rank[k - 1]);
        }
    SkinInfluences out;
    for (int i = 0; i < n; ++i) {
        out.joints[i] = items[i].first;
        out.weights[i] = items[i].second;
    }
    return out;
}

} // namespace

bool setJointWeights(SkinInfluences &influences, std::span<const PinnedWeight> pinned,
                     const JointTable &joints, bool autoNormalize, MirrorRole role)
{
    Work work;
    load(work, influences, joints);
    for (const PinnedWeight &p : pinned) {
        if (!p.joint.isValid() || !std::isfinite(p.weight) || joints.isLocked(p.joint))
            return false;
        const double value = std::clamp(double(p.weight), 0.0, 1.0);
        const int i = work.find(p.joint);
        if (i >= 0) {
            work.items[i].weight = value;
            work.items[i].pinned = true;
        } else if (value > 0.0 && !work.append(Slot{p.joint, value, false, true})) {
            return false;
        }
    }
    work.eraseIf([](const Slot &s) { return s.pinned && !(s.weight > 0.0); });
    if (!enforceBudget(work, SkinInfluences::kMaxInfluences, joints, role))
        return false;
    if (!fill(work, autoNormalize))
        return false;
    influences = store(work, &influences);
    return true;
}

bool normalizeInfluences(SkinInfluences &influences, const JointTable &joints)
{
    Work work;
    load(work, influences, joints);
    work.eraseIf([&](const Slot &s) {
        return !joints.contains(s.joint) || !std::isfinite(s.weight) || !(s.weight > 0.0);
    });
    if (!fill(work, false))
        return false;
    influences = store(work, &influences);
    return true;
}

bool limitInfluences(SkinInfluences &influences, int maxInfluences, const JointTable &joints,
                     MirrorRole role)
{
    if (maxInfluences < 1 || maxInfluences > SkinInfluences::kMaxInfluences)
        return false;
    Work work;
    load(work, influences, joints);
    if (!enforceBudget(work, maxInfluences, joints, role) || !fill(work, false))
        return false;
    influences = store(work, &influences);
    return true;
}

bool cleanInfluences(SkinInfluences &influences, float threshold, const JointTable &joints,
                     MirrorRole role)
{
    if (!std::isfinite(threshold))
        return false;
    Work work;
    load(work, influences, joints);
    double locked = 0.0;
    int strongestUnlocked = -1;
    bool anyAbove = false;
    for (int i = 0; i < work.n; ++i) {
        const Slot &s = work.items[i];
        if (s.locked) {
            locked += s.weight;
            continue;
        }
        if (s.weight > threshold)
            anyAbove = true;
        if (strongestUnlocked < 0 || sortsBefore(s, work.items[strongestUnlocked], joints, role))
            strongestUnlocked = i;
    }
    const bool lockedFill = locked >= 1.0 - kFullEpsilon;
    const JointId keep = !anyAbove && !lockedFill && strongestUnlocked >= 0
                             ? work.items[strongestUnlocked].joint
                             : JointId{};
    work.eraseIf([&](const Slot &s) {
        return !s.locked && s.weight <= threshold && !(keep.isValid() && s.joint == keep);
    });
    if (!fill(work, false))
        return false;
    influences = store(work, &influences);
    return true;
}

bool composeWithLocks(SkinInfluences &influences,
                      std::span<const std::pair<JointId, float>> unlocked, const JointTable &joints,
                      MirrorRole role)
{
    WideWork work;
    load(work, influences, joints);
    work.eraseIf([](const Slot &s) { return !s.locked; });
    double locked = 0.0;
    for (int i = 0; i < work.n; ++i)
        locked += work.items[i].weight;
    if (locked >= 1.0 - kFullEpsilon)
        unlocked = {}; // the locked joints hold the whole vertex: nothing else gets a share
    for (const auto &[joint, weight] : unlocked) {
        if (!joint.isValid() || joints.isLocked(joint) || !std::isfinite(weight) ||
            !(weight > 0.0f))
            continue;
        const int i = work.find(joint);
        if (i >= 0)
            work.items[i].weight += weight;
        else if (!work.append(Slot{joint, double(weight), false, false}))
            return false;
    }
    if (!enforceBudget(work, SkinInfluences::kMaxInfluences, joints, role) || !fill(work, false))
        return false;
    influences = store(work, &influences);
    return true;
}

SkinInfluences quantisedKeepingLocks(const SkinInfluences &influences, const JointTable &joints,
                                     MirrorRole role)
{
    Work work;
    load(work, influences, joints);
    if (work.n == 0)
        return {};
    // The unlocked weights round as units: one joint, or on a centre vertex a balanced l_/r_
    // pair, which must end on the same percent and so rounds in steps of two.
    struct Unit
    {
        Slot slot;       // weight: the unit's total
        JointId partner; // the pair's second joint, or invalid
        int percent = 0; // the unit's total
        double remainder = 0.0;
        int step() const { return partner.isValid() ? 2 : 1; }
    };
    Unit units[SkinInfluences::kMaxInfluences];
    int unitCount = 0, lockedPercent = 0;
    Work out;
    bool consumed[Work::kCapacity] = {};
    for (int i = 0; i < work.n; ++i) {
        const Slot &slot = work.items[i];
        if (slot.locked) {
            const int percent = int(std::lround(slot.weight * 100.0));
            out.append(Slot{slot.joint, double(float(percent) / 100.0f)});
            lockedPercent += percent;
            continue;
        }
        if (consumed[i])
            continue;
        Unit unit{slot, {}, 0, 0.0};
        const int partner = role == MirrorRole::Centre ? balancedPartner(work, i, joints) : -1;
        if (partner > i) {
            unit.partner = work.items[partner].joint;
            unit.slot.weight += work.items[partner].weight;
            consumed[partner] = true;
        }
        units[unitCount++] = unit;
    }
    const int budget = 100 - lockedPercent;
    if (budget < 0 || (unitCount == 0 && budget != 0))
        return influences.quantisedToPercent(); // the locks cannot hold: MS3D's own rounding
    // Largest-remainder rounding of the units to `budget`, the strongest first on ties; a unit
    // rounding to 0 is dropped and the rest rounded again (the MS3D encoder's rule). Insertion
    // sort: at most four units (std::sort trips GCC's array-bounds analysis here).
    for (int i = 1; i < unitCount; ++i)
        for (int k = i; k > 0 && sortsBefore(units[k].slot, units[k - 1].slot, joints, role); --k)
            std::swap(units[k], units[k - 1]);
    while (unitCount > 0) {
        double total = 0.0;
        for (int i = 0; i < unitCount; ++i)
            total += units[i].slot.weight;
        if (!(total > 0.0))
            return influences.quantisedToPercent();
        int sum = 0;
        for (int i = 0; i < unitCount; ++i) {
            const double exact = units[i].slot.weight * budget / total;
            const int step = units[i].step();
            const double floor = std::floor(exact / step) * step;
            units[i].percent = int(floor);
            units[i].remainder = exact - floor;
            sum += units[i].percent;
        }
        for (int deficit = budget - sum; deficit > 0;) {
            int best = -1;
            for (int i = 0; i < unitCount; ++i)
                if (units[i].remainder >= 0.0 && units[i].step() <= deficit &&
                    (best < 0 || units[i].remainder > units[best].remainder))
                    best = i;
            if (best < 0) {
                // Only pairs are left for a single percent: one side gets it (off by 1 %).
                for (int i = 0; i < unitCount; ++i)
                    if (best < 0 || units[i].remainder > units[best].remainder)
                        best = i;
                units[best].percent += 1;
                break;
            }
            units[best].percent += units[best].step();
            deficit -= units[best].step();
            units[best].remainder = -1.0;
        }
        int kept = 0;
        for (int i = 0; i < unitCount; ++i)
            if (units[i].percent > 0)
                units[kept++] = units[i];
        if (kept == unitCount)
            break;
        unitCount = kept;
    }
    for (int i = 0; i < unitCount; ++i) {
        const Unit &u = units[i];
        if (!u.partner.isValid()) {
            out.append(Slot{u.slot.joint, double(float(u.percent) / 100.0f)});
            continue;
        }
        const int second = u.percent / 2;
        const int first = u.percent - second; // a single percent a pair had to take
        out.append(Slot{u.slot.joint, double(float(first) / 100.0f)});
        if (second > 0)
            out.append(Slot{u.partner, double(float(second) / 100.0f)});
    }
    return store(out, &influences);
}

SkinInfluences mirroredInfluences(const SkinInfluences &influences, const JointTable &joints)
{
    Work work;
    const int count = influences.count();
    for (int i = 0; i < count; ++i) {
        const JointId joint = joints.mirrored(influences.joints[i]);
        const int k = work.find(joint);
        if (k >= 0)
            work.items[k].weight += influences.weights[i]; // inconsistent names: merge
        else
            work.append(Slot{joint, double(influences.weights[i])});
    }
    return store(work, nullptr); // the partners in the slots of their sides' joints
}

} // namespace marionette
