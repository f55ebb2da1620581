#pragma once

#include "mesheditresult.h"

#include "model/skininfluences.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace marionette {

struct DocumentContent;

/// A vertex of a MeshSoup: one MS3D (source) vertex with its data.
struct SoupVertex
{
    OpenMesh::Vec3f position{0, 0, 0};
    SkinInfluences weights;
    std::uint8_t flags = 0;
    bool removed = false;
};

/// A triangle corner: its vertex and the per-corner normal and texture coordinate.
struct SoupCorner
{
    int vertex = -1;
    OpenMesh::Vec3f normal{0, 0, 0};
    OpenMesh::Vec2f uv{0, 0};
};

/// A triangle of a MeshSoup with its MS3D data; `sourceFace` is the face of the input mesh it
/// stands for (-1 for a new one).
struct SoupTriangle
{
    std::array<SoupCorner, 3> corners;
    int group = 0;
    std::uint16_t flags = 0;
    std::uint8_t smoothing = 1;
    int sourceFace = -1;
    bool removed = false;
};

/// A document mesh taken apart into MS3D's own terms (source vertices, triangles with corner
/// data), edited by the modelling operations, and put back together by finish(), which builds
/// the mesh with MeshBuilder: exactly what the MS3D reader builds from the same triangles, so
/// every result survives a save and reload unchanged. Corner copies (meshprops::sourceVertex)
/// are folded into their source vertex here, which is why operations that add, remove or rewire
/// triangles work on a soup: the half-edge mesh cannot see across those copies.
class MeshSoup
{
public:
    /// The mesh part of `content` (source vertices keep their indices, faces theirs).
    explicit MeshSoup(const DocumentContent &content);
    /// A working mesh after OpenMesh operations: vertices and faces marked deleted are skipped,
    /// vertices with meshprops::sourceVertex equal to themselves (or beyond the property) are
    /// source vertices, the others fold into theirs.
    MeshSoup(const Mesh &mesh, const std::vector<MeshGroup> &groups,
             const std::vector<Material> &materials);

    std::vector<SoupVertex> vertices;
    std::vector<SoupTriangle> triangles;
    std::vector<MeshGroup> groups;
    std::vector<Material> materials;

    /// For a soup of a working mesh: which triangles were already degenerate is judged on
    /// `original` (the document's mesh), face f of the working mesh standing for original face
    /// `originalFace[f]` (f itself when the span is empty; -1 for a new face).
    void judgeAgainst(const Mesh &original, std::span<const int> originalFace = {});

    /// Soup vertex a mesh vertex of the input stands for (its source vertex), -1 when out of
    /// range or deleted.
    int vertexOf(int meshVertex) const;
    /// Soup triangle of input face `face`, -1 when out of range or deleted.
    int triangleOf(int face) const;
    /// Distinct soup vertices of the given mesh vertices (duplicates folded, invalid dropped),
    /// ascending.
    std::vector<int> vertexSelection(std::span<const int> meshVertices) const;
    /// Distinct live soup triangles of the given faces, ascending.
    std::vector<int> triangleSelection(std::span<const int> faces) const;

    /// Appends a group named `baseName` + the first free number ("Sphere01"), returns its index.
    int addGroup(const QString &baseName, int materialIndex = -1);
    int addVertex(const SoupVertex &vertex);
    int addTriangle(const SoupTriangle &triangle);
    /// Number of vertices and triangles not removed.
    int liveVertexCount() const;
    int liveTriangleCount() const;

    /// Corner normals at `vertex` are recomputed from the smoothing groups by finish().
    void recomputeNormalsAt(int vertex);
    /// The same for the three corners' vertices of `triangle`.
    void recomputeNormalsOf(int triangle);
    /// Marks removed each of `candidates` that no live triangle uses any more.
    void removeUnusedVertices(std::span<const int> candidates);

    /// Checks and builds the result. Refused when a triangle the operation made or changed has
    /// fewer than three distinct corners or no area (triangles that were already degenerate are
    /// left alone), when a coordinate is not finite, or when the model would exceed what MS3D
    /// holds. Group lists (MeshGroup::triangleOrder) keep their order for the triangles that
    /// remain; new triangles follow. `selectVertices` and `selectTriangles` (soup indices)
    /// become the result's selection.
    MeshEditResult finish(const QString &text, std::span<const int> selectVertices = {},
                          std::span<const int> selectTriangles = {});

private:
    void read(const Mesh &mesh);
    QString checkTriangles(const std::vector<int> &triangleIndex) const;

    std::vector<int> m_vertexOfMesh;
    std::vector<int> m_triangleOfFace;
    std::vector<std::uint8_t> m_sourceWasDegenerate; ///< per input face
    std::vector<std::uint8_t> m_recompute;           ///< per soup vertex
    bool m_hasWeights = false;
};

} // namespace marionette
