#pragma once

#include "mesheditresult.h"

#include <Eigen/Core>

#include <array>

namespace marionette {

struct DocumentContent;

/// MilkShape's Vertex tool: a new vertex at `position` (unskinned, no flags), in no triangle
/// yet. The result selects it. Refused for a non-finite position or a model at MS3D's limit.
MeshEditResult addVertex(const DocumentContent &content, const Eigen::Vector3d &position);

/// MilkShape's Face tool: a triangle on three existing vertices (mesh indices, corner copies
/// stand for their source), wound so that it faces a camera looking along `viewDirection` (its
/// normal points back at the camera). It goes into `group`, or with -1 into the group most
/// triangles around its corners belong to (without neighbours: the last group that has no
/// triangles yet, else a new group "Group01"), with that
/// neighbour's smoothing group (else 1); its corner normals, and those around its corners, come
/// from the smoothing groups; its UVs are 0 (see projectUvsFromView). The result selects it.
/// Refused for fewer than three distinct vertices, corners on one line, a triangle seen
/// edge-on, one that already exists, or a group that does not exist.
MeshEditResult addTriangle(const DocumentContent &content, const std::array<int, 3> &vertices,
                           const Eigen::Vector3d &viewDirection, int group = -1);

} // namespace marionette
