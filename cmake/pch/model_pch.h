// Precompiled for marionette_model and every test that links it (see cmake/MarionettePch.cmake):
// the heavy headers nearly every model TU pulls in (OpenMesh's mesh kernel, Eigen, Qt Core/Gui).
// Only system/third-party headers here: a change to our own headers never rebuilds the PCH.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <QByteArray>
#include <QCoreApplication>
#include <QHash>
#include <QImage>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QUndoStack>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>
