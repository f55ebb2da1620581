#pragma once

#include "model/material.h"

#include <OpenMesh/Core/Geometry/VectorT.hh>

#include <QStringList>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace marionette {

/// What an OpenMesh reader delivered, before triangulation and before OpenMesh connectivity:
/// the file's vertices in file order and its polygons as corner lists, with the normals and
/// texture coordinates the file gave per vertex or per corner (flags say which are present).
/// Polygon p has corners [polygonStart[p], polygonStart[p + 1]); repeated corners are already
/// removed and every polygon has at least three distinct vertices.
struct OpenMeshPolygonSoup
{
    std::vector<OpenMesh::Vec3f> positions;
    std::vector<OpenMesh::Vec3f> vertexNormals; // one per vertex once any normal was given
    std::vector<std::uint8_t> hasVertexNormal;  // 0/1 per vertex (same size as vertexNormals)
    std::vector<OpenMesh::Vec2f> vertexUvs;
    std::vector<std::uint8_t> hasVertexUv;

    std::vector<int> polygonStart{0};
    std::vector<int> cornerVertex;
    std::vector<OpenMesh::Vec3f> cornerNormals; // one per corner once any corner normal was given
    std::vector<std::uint8_t> hasCornerNormal;
    std::vector<OpenMesh::Vec2f> cornerUvs;
    std::vector<std::uint8_t> hasCornerUv;
    std::vector<OpenMesh::Vec3f> polygonNormals; // facet normals (STL), one per polygon if any
    std::vector<std::uint8_t> hasPolygonNormal;

    /// Corner data by index into shared pools (OBJ "f v/t/n"): when cornerUvIndex is not empty,
    /// corner k's UV is uvPool[cornerUvIndex[k]] (-1: none), and likewise for normals. Cheaper
    /// than a copy per corner for files of millions of faces.
    std::vector<OpenMesh::Vec2f> uvPool;
    std::vector<int> cornerUvIndex;
    std::vector<OpenMesh::Vec3f> normalPool;
    std::vector<int> cornerNormalIndex;

    /// Texture file names the reader found (OBJ map_Kd, PLY TextureFile), in file order.
    QStringList textures;

    /// The parts of the file that become MS3D groups: a face group and the material it is drawn
    /// with (OBJ "g"/"o" and "usemtl"; an empty group name stands for the file's name, an empty
    /// material for a default one). Polygon p belongs to part polygonPart[p]; with no parts
    /// everything is one group with one default material.
    struct Part
    {
        QString group;
        QString material;
    };
    std::vector<Part> parts;
    std::vector<int> polygonPart;
    /// Materials the file describes (an OBJ's .mtl), matched to parts by name.
    std::vector<Material> materials;

    int polygonCount() const { return static_cast<int>(polygonStart.size()) - 1; }
    int vertexCount() const { return static_cast<int>(positions.size()); }
};

/// A double vector as floats; values beyond float range become ±infinity explicitly (a plain
/// conversion is undefined behaviour), so the coordinate check refuses them.
inline OpenMesh::Vec3f toFloat(const OpenMesh::Vec3d &v)
{
    OpenMesh::Vec3f out;
    for (int k = 0; k < 3; ++k) {
        const double x = v[k];
        out[k] = std::abs(x) > double(std::numeric_limits<float>::max())
                     ? (x > 0 ? 1.0f : -1.0f) * std::numeric_limits<float>::infinity()
                     : static_cast<float>(x);
    }
    return out;
}

} // namespace marionette
