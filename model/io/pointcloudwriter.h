#pragma once

#include "ioerror.h"

#include <Eigen/Core>
#include <QString>

#include <span>

namespace marionette {

/// Writes `points` as a PLY point cloud (binary little-endian, float x y z, no faces) through
/// OpenMesh's PLY writer into a QSaveFile: on failure false, `*error` names the file and the
/// reason, and no partial file is left. For reach envelopes (marionette-cli reach).
bool writePointCloudPly(const QString &path, std::span<const Eigen::Vector3d> points,
                        IoError *error);

} // namespace marionette
