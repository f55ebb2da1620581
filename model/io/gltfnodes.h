#pragma once

#include "tinygltf.h"

#include <Eigen/Core>
#include <QString>

#include <vector>

namespace marionette {

/// The node hierarchy of a glTF model, checked: every child index exists, no node has two
/// parents, no cycles, every transform finite. Default-pose matrices (column vectors, metres).
struct GltfNodeGraph
{
    std::vector<int> parent;            ///< -1 for roots
    std::vector<Eigen::Matrix4d> local; ///< node transform (matrix or T·R·S)
    std::vector<Eigen::Matrix4d> world; ///< product of the locals from the root down
    std::vector<int> order;             ///< every node, parents before children (depth first)
    std::vector<int> sceneNodes;        ///< nodes of the scene to import, in `order`

    /// False with the reason when the hierarchy or a transform is broken.
    bool build(const tinygltf::Model &model, QString *problem);
};

/// The rotation part of an affine matrix without its scale (polar decomposition), and that
/// scale (mean of the column lengths).
Eigen::Matrix3d gltfRotationOf(const Eigen::Matrix3d &linear, double *scale = nullptr);

} // namespace marionette
