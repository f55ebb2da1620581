#include "gltfnodes.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <QCoreApplication>

#include <cmath>

namespace marionette {
namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(GltfFormat)
};

bool finite(const std::vector<double> &v)
{
    for (double x : v) {
        if (!std::isfinite(x))
            return false;
    }
    return true;
}

bool localMatrix(const tinygltf::Node &node, Eigen::Matrix4d *out)
{
    if (!finite(node.matrix) || !finite(node.translation) || !finite(node.rotation) ||
        !finite(node.scale))
        return false;
    if (node.matrix.size() == 16) {
        *out = Eigen::Map<const Eigen::Matrix4d>(node.matrix.data()); // column-major
        return true;
    }
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    if (node.translation.size() == 3)
        t.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4) {
        Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1],
                             node.rotation[2]);
        if (q.norm() < 1e-12)
            return false;
        t.rotate(q.normalized());
    }
    if (node.scale.size() == 3)
        t.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
    *out = t.matrix();
    return true;
}

} // namespace

Eigen::Matrix3d gltfRotationOf(const Eigen::Matrix3d &linear, double *scale)
{
    if (scale)
        *scale = (linear.col(0).norm() + linear.col(1).norm() + linear.col(2).norm()) / 3.0;
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(linear, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
    if (r.determinant() < 0) { // a mirroring transform: keep a proper rotation
        Eigen::Matrix3d u = svd.matrixU();
        u.col(2) = -u.col(2);
        r = u * svd.matrixV().transpose();
    }
    return r;
}

bool GltfNodeGraph::build(const tinygltf::Model &model, QString *problem)
{
    const int n = static_cast<int>(model.nodes.size());
    parent.assign(n, -1);
    local.assign(n, Eigen::Matrix4d::Identity());
    world.assign(n, Eigen::Matrix4d::Identity());
    order.clear();
    sceneNodes.clear();
    for (int i = 0; i < n; ++i) {
        if (!localMatrix(model.nodes[i], &local[i])) {
            *problem = Text::tr("node %1 has an invalid transform").arg(i);
            return false;
        }
        for (int child : model.nodes[i].children) {
            if (child < 0 || child >= n) {
                *problem = Text::tr("node %1 has a child %2 that does not exist").arg(i).arg(child);
                return false;
            }
            if (parent[child] >= 0 || child == i) {
                *problem = Text::tr("node %1 is a child of more than one node").arg(child);
                return false;
            }
            parent[child] = i;
        }
    }
    // Depth first from the roots, without recursion (a hostile file may nest deeply). A node
    // never reached from a root sits on a cycle.
    std::vector<char> seen(n, 0);
    std::vector<int> stack;
    for (int root = n - 1; root >= 0; --root) {
        if (parent[root] < 0)
            stack.push_back(root);
    }
    while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        seen[i] = 1;
        order.push_back(i);
        world[i] = parent[i] < 0 ? local[i] : Eigen::Matrix4d(world[parent[i]] * local[i]);
        const std::vector<int> &children = model.nodes[i].children;
        for (auto it = children.rbegin(); it != children.rend(); ++it)
            stack.push_back(*it);
    }
    if (static_cast<int>(order.size()) != n) {
        *problem = Text::tr("the node hierarchy has a cycle");
        return false;
    }
    // The scene to import: the default one, else the first, else every node.
    std::vector<char> inScene(n, model.scenes.empty() ? 1 : 0);
    if (!model.scenes.empty()) {
        const int s = model.defaultScene >= 0 && model.defaultScene < int(model.scenes.size())
                          ? model.defaultScene
                          : 0;
        for (int root : model.scenes[s].nodes) {
            if (root < 0 || root >= n) {
                *problem = Text::tr("the scene lists a node %1 that does not exist").arg(root);
                return false;
            }
            inScene[root] = 1;
        }
    }
    for (int i : order) {
        if (parent[i] >= 0 && inScene[parent[i]])
            inScene[i] = 1;
        if (inScene[i])
            sceneNodes.push_back(i);
    }
    return true;
}

} // namespace marionette
