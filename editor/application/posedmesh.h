#pragma once

#include "model/changeevent.h"
#include "model/deformedmesh.h"
#include "model/document.h"
#include "model/raycast.h"
#include "model/trianglebvh.h"

#include <QObject>
#include <QPointer>

#include <cstdint>
#include <span>
#include <vector>

namespace marionette {

/// The mesh as the viewport receives it: per-vertex positions and normals, per-corner normals,
/// three vertex indices per triangle.
struct MeshArrays
{
    std::span<const float> vertexPositions; // 3 per vertex
    std::span<const float> vertexNormals;   // 3 per vertex
    std::span<const float> cornerNormals;   // 3 per corner (may be empty: vertex normals used)
    std::span<const std::uint32_t> triangles;
};

/// The document's mesh as the user sees it: skinned in the rig's preview pose (DeformedMesh), or
/// the rest mesh when the rig cannot skin it. One copy shared by the 3D views (what they draw)
/// and the tools (what they pick, select and paint on), so both always agree. It follows the
/// document by itself and then emits changed() saying what moved:
/// - `MeshTopology`: new arrays (views rebuild their buffers);
/// - `MeshGeometry`: same arrays, new positions/normals (a pose change, or rest vertices moved
///   by a drag or transform: the cheap paths);
/// - `Weights` and `Selection` are passed on with their vertex lists (colours only).
class PosedMesh : public QObject
{
    Q_OBJECT

public:
    explicit PosedMesh(QObject *parent = nullptr);

    void setDocument(Document *document);
    Document *document() const { return m_document; }

    MeshArrays arrays() const;
    std::span<const float> positions() const { return arrays().vertexPositions; }
    std::span<const std::uint32_t> triangles() const { return arrays().triangles; }
    int vertexCount() const { return static_cast<int>(positions().size() / 3); }
    int triangleCount() const { return static_cast<int>(triangles().size() / 3); }
    /// True when the arrays come from skinning (false: the rest mesh).
    bool isSkinned() const { return m_skinned; }
    /// True when some joint has a pose (the drawn mesh then differs from the rest mesh).
    bool isPosed() const;
    /// Joint world matrices in the current pose (rig order; empty when not skinned).
    std::span<const Eigen::Matrix4d> jointWorld() const { return m_deformed.jointWorld(); }

    /// Nearest hit of `ray` on the drawn (posed) mesh, through a BVH kept in step with it.
    TriangleHit raycast(const Ray &ray) const;
    /// Face-level normal of triangle `t` in the drawn mesh (unit, or zero when degenerate).
    Eigen::Vector3f triangleNormal(int t) const;

Q_SIGNALS:
    void changed(const marionette::ChangeEvent &event);

private:
    void documentChanged(const ChangeEvent &event);
    void rebuild();
    /// The cheap path for moved rest vertices (all when `vertices` is empty); false when the
    /// mesh must be rebuilt instead.
    bool updateGeometry(std::span<const int> vertices);
    void readRestMesh();

    QPointer<Document> m_document;
    QMetaObject::Connection m_connection;
    DeformedMesh m_deformed;
    bool m_skinned = false;
    std::vector<float> m_positions, m_normals, m_cornerNormals;
    std::vector<std::uint32_t> m_triangles;
    mutable TriangleBvh m_bvh;
    mutable bool m_bvhBuilt = false;
    mutable bool m_bvhStale = false;
};

} // namespace marionette
