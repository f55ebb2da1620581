#pragma once

namespace marionette {

/// Where a vertex sits for the mirror-symmetric tie rules of influenceedit.h, so that an exactly
/// mirror-symmetric input gives an exactly mirror-symmetric result even where weights tie
/// (MirrorVertexMap::roleOf()).
enum class MirrorRole {
    /// No mirror, or the +x vertex of a pair: equal weights are ordered by joint id.
    None,
    /// The -x vertex of a pair: equal weights are ordered by their l_/r_ partners' ids, which
    /// is the order the +x vertex uses for the same joints.
    NegativeSide,
    /// A vertex that is its own mirror: an l_/r_ pair with equal weights stays equal (dropped
    /// together by the four-influence budget, rounded together to whole percents).
    Centre,
};

} // namespace marionette
