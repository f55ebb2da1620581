#pragma once

#include "jointid.h"

#include <array>
#include <span>
#include <utility>

namespace marionette {

/// Skin weights of one vertex: up to 4 (joint, weight) slots, filled in order from slot 0, weights
/// > 0 summing to 1 (or no slot at all: an unskinned vertex, which stays at its bind position).
/// The slots are in no particular order: a file's order is kept as read (MilkShape's influence
/// order survives a round trip), and fromPairs() puts new weights strongest first. Compare
/// weights of one joint with weightOf(), not by slot. Floats inside; MS3D's whole percents are
/// converted at the edge.
struct SkinInfluences
{
    static constexpr int kMaxInfluences = 4;

    std::array<JointId, kMaxInfluences> joints{};
    std::array<float, kMaxInfluences> weights{};

    /// Number of used slots (a slot is used when its joint is valid and its weight > 0).
    int count() const;
    bool isEmpty() const { return count() == 0; }
    /// Weight of `joint` in this vertex (0 if it has none).
    float weightOf(JointId joint) const;

    /// All weight on one joint.
    static SkinInfluences single(JointId joint);
    /// From any number of (joint, weight) pairs: merges duplicate joints, drops weights <= 0,
    /// keeps the 4 largest, renormalises to 1, sorts descending. Empty when nothing is left.
    static SkinInfluences fromPairs(std::span<const std::pair<JointId, float>> pairs);

    /// These weights as MS3D stores them: whole percents summing to 100 (largest-remainder
    /// rounding), decoded back to floats exactly as the MS3D reader decodes them, slots in the
    /// same order. Weights in this
    /// form survive a save and reload bit for bit; every weight-producing path applies it.
    SkinInfluences quantisedToPercent() const;
    bool isQuantisedToPercent() const { return *this == quantisedToPercent(); }

    friend bool operator==(const SkinInfluences &, const SkinInfluences &) = default;
};

} // namespace marionette
