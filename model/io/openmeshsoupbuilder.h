#pragma once

#include "openmeshpolygonsoup.h"

#include <QString>
#include <QStringList>

#include <atomic>
#include <functional>

namespace marionette {

struct DocumentContent;

/// Turns what an OpenMesh reader delivered into a document: checks coordinates, triangulates
/// polygons, builds the OpenMesh triangle mesh through MeshBuilder (faces OpenMesh rejects are
/// kept with duplicated corners, recorded in meshprops::sourceVertex), fills vertex and corner
/// normals and corner UVs, and makes the soup's parts MS3D groups with their materials (one
/// group named after the file and one default material when the file has no parts). Group and
/// material names are made MS3D-safe (Ms3dNames) as they are read.
class OpenMeshSoupBuilder
{
public:
    struct Report
    {
        qint64 polygonsSplit = 0;
        qint64 trianglesFromPolygons = 0;
        qint64 duplicatedTriangles = 0;
        qint64 invalidNormals = 0;
        qint64 invalidUvs = 0;
        /// Polygons whose outline could not be ear-clipped and were split as a fan.
        qint64 fannedPolygons = 0;
        /// Group and material names changed to what MS3D can store ("“old” → “new”").
        QStringList renamedGroups;
        QStringList renamedMaterials;
    };

    /// `groupName` names the mesh group; `indexBase` numbers vertices in messages (1 for OBJ).
    /// `progress` (may be empty) gets 0..100 for this stage; `cancel` is polled. On failure
    /// returns false with `*reason` and leaves `*out` untouched; on success *out is replaced.
    static bool build(const OpenMeshPolygonSoup &soup, const QString &groupName, int indexBase,
                      const std::atomic<bool> *cancel, const std::function<void(int)> &progress,
                      DocumentContent *out, Report *report, QString *reason);
};

} // namespace marionette
