#pragma once

#include "dhlink.h"

#include <Eigen/Core>

#include <span>
#include <string>

namespace marionette {

/// Evaluates a DH chain: A_i = links[i].matrix(q[i]) and T = A_1·A_2·…·A_n (the paper's chain
/// rule). Outputs are optional but at least one must be given. No allocation in run().
struct DhChainJob
{
    // Inputs.
    std::span<const DhLink> links;
    /// Joint values, one per link (radians for revolute, metres for prismatic); empty = all 0.
    std::span<const double> q;

    // Outputs.
    /// A_i per link (size == links.size()), or empty.
    std::span<Eigen::Matrix4d> linkMatrices;
    /// Running products T_i = A_1…A_i per link (size == links.size()), or empty.
    std::span<Eigen::Matrix4d> cumulative;
    /// T = A_1…A_n (identity for an empty chain), or nullptr.
    Eigen::Matrix4d *transform = nullptr;

    bool validate(std::string *error = nullptr) const;
    /// False (and does nothing) when validate() fails.
    bool run() const;
};

} // namespace marionette
