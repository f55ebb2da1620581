#pragma once

#include "mesh.h"

#include <cstddef>

namespace marionette {

/// Bytes an OpenMesh mesh of the document holds: connectivity, geometry and every property
/// (an estimate from element counts, for the undo history's memory budget).
std::size_t meshMemoryUsage(const Mesh &mesh);

} // namespace marionette
