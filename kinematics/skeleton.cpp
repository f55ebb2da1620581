#include "skeleton.h"

#include "rotation.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace marionette {

namespace {

bool isFinite(const Eigen::Vector3d &v)
{
    return v.allFinite();
}

std::nullopt_t fail(SkeletonIssue issue, int joint, const std::string &name, std::string detail,
                    std::string *error, SkeletonError *details)
{
    SkeletonError e{issue, joint, name, std::move(detail)};
    if (error)
        *error = e.message();
    if (details)
        *details = std::move(e);
    return std::nullopt;
}

} // namespace

std::string SkeletonError::message() const
{
    const std::string who =
        jointName.empty() ? "joint #" + std::to_string(joint) : "joint '" + jointName + "'";
    switch (issue) {
    case SkeletonIssue::None:
        return {};
    case SkeletonIssue::EmptyName:
        return who + ": empty name";
    case SkeletonIssue::DuplicateName:
        return who + ": duplicate name (also joint #" + detail + ")";
    case SkeletonIssue::UnknownParent:
        return who + ": unknown parent '" + detail + "'";
    case SkeletonIssue::Cycle:
        return who + ": cycle in the parent chain (" + detail + ")";
    case SkeletonIssue::NotFinite:
        return who + ": " + detail + " is not finite";
    case SkeletonIssue::ZeroHingeAxis:
        return who + ": hinge axis has zero length";
    case SkeletonIssue::InvalidLimits:
        return who + ": invalid limits: " + detail;
    }
    return who;
}

std::optional<Skeleton> Skeleton::build(const SkeletonDescription &description, std::string *error,
                                        SkeletonError *details)
{
    const std::vector<JointDescription> &joints = description.joints;
    const int count = static_cast<int>(joints.size());

    // Per-joint checks first, in description order, so the first error reported is the first
    // bad joint a reader of the file would find.
    std::unordered_map<std::string_view, int> byName;
    byName.reserve(joints.size());
    for (int i = 0; i < count; ++i) {
        const JointDescription &j = joints[i];
        if (j.name.empty())
            return fail(SkeletonIssue::EmptyName, i, j.name, {}, error, details);
        const auto [it, inserted] = byName.emplace(j.name, i);
        if (!inserted)
            return fail(SkeletonIssue::DuplicateName, i, j.name, std::to_string(it->second), error,
                        details);
        if (!isFinite(j.offset))
            return fail(SkeletonIssue::NotFinite, i, j.name, "offset", error, details);
        if (!isFinite(j.restRotation))
            return fail(SkeletonIssue::NotFinite, i, j.name, "rest rotation", error, details);
        if (j.type == JointType::Hinge) {
            if (!isFinite(j.axis))
                return fail(SkeletonIssue::NotFinite, i, j.name, "axis", error, details);
            if (j.axis.norm() < 1e-12)
                return fail(SkeletonIssue::ZeroHingeAxis, i, j.name, {}, error, details);
        }
        std::string limitError;
        if (!j.limits.validate(&limitError))
            return fail(SkeletonIssue::InvalidLimits, i, j.name, limitError, error, details);
    }

    std::vector<int> parentOf(count, -1);
    for (int i = 0; i < count; ++i) {
        const JointDescription &j = joints[i];
        if (j.parent.empty())
            continue;
        const auto it = byName.find(j.parent);
        if (it == byName.end())
            return fail(SkeletonIssue::UnknownParent, i, j.name, j.parent, error, details);
        parentOf[i] = it->second;
    }

    // Stable topological order: walk the description; before placing a joint, place its
    // unplaced ancestors (top-down). Input that is already parents-first comes out unchanged,
    // and siblings keep their relative order. A joint met again while its own ancestor walk is
    // still open closes a cycle.
    enum class State : std::uint8_t { Unplaced, Visiting, Placed };
    std::vector<State> state(count, State::Unplaced);
    std::vector<int> order;
    order.reserve(count);
    std::vector<int> pending;
    for (int i = 0; i < count; ++i) {
        if (state[i] == State::Placed)
            continue;
        pending.clear();
        int k = i;
        while (k >= 0 && state[k] != State::Placed) {
            if (state[k] == State::Visiting) {
                // k is on the open walk: the loop runs from k through its descendants on the
                // walk back to k. Report it from the loop's first joint in description order.
                std::vector<int> loop(std::find(pending.begin(), pending.end(), k), pending.end());
                const int first = *std::min_element(loop.begin(), loop.end());
                const auto start = std::find(loop.begin(), loop.end(), first);
                std::rotate(loop.begin(), start, loop.end());
                // `pending` runs child -> parent, so the loop reads "a -> parent of a -> ...".
                std::string path;
                for (int m : loop)
                    path += joints[m].name + " -> ";
                path += joints[first].name;
                return fail(SkeletonIssue::Cycle, first, joints[first].name, path, error, details);
            }
            state[k] = State::Visiting;
            pending.push_back(k);
            k = parentOf[k];
        }
        for (auto it = pending.rbegin(); it != pending.rend(); ++it) {
            state[*it] = State::Placed;
            order.push_back(*it);
        }
    }

    Skeleton s;
    std::vector<int> newIndex(count, -1);
    for (int n = 0; n < count; ++n)
        newIndex[order[n]] = n;
    s.m_names.reserve(count);
    for (int n = 0; n < count; ++n) {
        const JointDescription &j = joints[order[n]];
        s.m_names.push_back(j.name);
        s.m_parents.push_back(parentOf[order[n]] < 0 ? -1 : newIndex[parentOf[order[n]]]);
        s.m_offsets.push_back(j.offset);
        s.m_restRotations.push_back(j.restRotation);
        s.m_types.push_back(j.type);
        s.m_axes.push_back(j.type == JointType::Hinge ? Eigen::Vector3d(j.axis.normalized())
                                                      : j.axis);
        s.m_limits.push_back(j.limits);
        s.m_sourceIndices.push_back(order[n]);
        Eigen::Matrix4d rest = Eigen::Matrix4d::Identity();
        rest.topLeftCorner<3, 3>() = ballRotation(j.restRotation);
        rest.topRightCorner<3, 1>() = j.offset;
        s.m_restLocal.push_back(rest);
    }
    return s;
}

int Skeleton::indexOf(std::string_view name) const
{
    const auto it = std::find(m_names.begin(), m_names.end(), name);
    return it == m_names.end() ? -1 : static_cast<int>(it - m_names.begin());
}

std::vector<int> Skeleton::chainTo(int joint, int ancestor) const
{
    std::vector<int> chain;
    if (joint < 0 || joint >= jointCount() || ancestor >= jointCount())
        return chain;
    for (int k = joint; k >= 0; k = m_parents[k]) {
        chain.push_back(k);
        if (k == ancestor)
            break;
    }
    if (ancestor >= 0 && chain.back() != ancestor)
        return {};
    std::reverse(chain.begin(), chain.end());
    return chain;
}

SkeletonDescription Skeleton::description() const
{
    SkeletonDescription d;
    d.joints.reserve(m_names.size());
    for (int i = 0; i < jointCount(); ++i) {
        JointDescription j;
        j.name = m_names[i];
        j.parent = m_parents[i] < 0 ? std::string() : m_names[m_parents[i]];
        j.offset = m_offsets[i];
        j.restRotation = m_restRotations[i];
        j.type = m_types[i];
        j.axis = m_axes[i];
        j.limits = m_limits[i];
        d.joints.push_back(std::move(j));
    }
    return d;
}

} // namespace marionette
