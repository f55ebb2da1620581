#include "vertextransforms.h"

#include "meshsoup.h"
#include "modellingtr.h"
#include "smoothingnormals.h"

#include "model/documentcontent.h"
#include "model/meshproperties.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>

namespace marionette {

namespace {

/// Source vertex of every mesh vertex.
std::vector<int> sourcesOf(const Mesh &mesh)
{
    const auto source = meshprops::sourceVertex(mesh);
    std::vector<int> out(mesh.n_vertices());
    for (size_t v = 0; v < out.size(); ++v)
        out[v] = v < source.size() ? source[v] : static_cast<int>(v);
    return out;
}

/// Selected flag per mesh vertex (corner copies follow their source); the count of selected
/// source vertices in *count.
std::vector<std::uint8_t> selectionMask(const Mesh &mesh, const std::vector<int> &sources,
                                        std::span<const int> vertices, int *count)
{
    const int n = static_cast<int>(mesh.n_vertices());
    std::vector<std::uint8_t> selected(n, 0);
    *count = 0;
    for (int v : vertices) {
        if (v < 0 || v >= n)
            continue;
        const int s = sources[v];
        if (s >= 0 && s < n && !selected[s]) {
            selected[s] = 1;
            ++*count;
        }
    }
    for (int v = 0; v < n; ++v) {
        if (sources[v] != v && sources[v] >= 0 && sources[v] < n)
            selected[v] = selected[sources[v]];
    }
    return selected;
}

OpenMesh::Vec3f toVec(const Eigen::Vector3d &p)
{
    return OpenMesh::Vec3f(float(p.x()), float(p.y()), float(p.z()));
}

Eigen::Vector3d toEigen(const OpenMesh::Vec3f &p)
{
    return {p[0], p[1], p[2]};
}

/// True when L = s·Q with Q orthogonal and s > 0 (normals then turn with the triangles).
bool isSimilarity(const Eigen::Matrix3d &linear)
{
    const Eigen::Matrix3d gram = linear.transpose() * linear;
    const double s2 = gram.trace() / 3.0;
    return s2 > 0.0 && (gram - s2 * Eigen::Matrix3d::Identity()).norm() <= 1e-9 * s2;
}

OpenMesh::Vec3f turned(const Eigen::Matrix3d &normalMatrix, const OpenMesh::Vec3f &n)
{
    const Eigen::Vector3d t = normalMatrix * toEigen(n);
    const double length = t.norm();
    return length > 0.0 ? toVec(t / length) : n;
}

/// The three corner halfedges of a face, in the MS3D writer's order.
std::array<OpenMesh::HalfedgeHandle, 3> cornersOf(const Mesh &mesh, OpenMesh::FaceHandle f)
{
    const OpenMesh::HalfedgeHandle h0 = mesh.halfedge_handle(f);
    const OpenMesh::HalfedgeHandle h1 = mesh.next_halfedge_handle(h0);
    return {h0, h1, mesh.next_halfedge_handle(h1)};
}

QString collapseMessage(int collapsed, int first)
{
    return QCoreApplication::translate(
               "Modelling",
               "%n triangle(s) would collapse into a line or a point (the first would be triangle "
               "%1). Move their corners apart, or delete those triangles first.",
               nullptr, collapsed)
        .arg(first);
}

/// The transform as a topology edit: positions through the soup, triangles whose corners all
/// move rewound (det L < 0), normals turned or recomputed.
MeshEditResult mirroredEdit(const DocumentContent &content, const std::vector<int> &sources,
                            const std::vector<std::uint8_t> &selected,
                            const std::vector<OpenMesh::Vec3f> &newPoints, bool similarity,
                            const Eigen::Matrix3d &normalMatrix, const QString &text)
{
    MeshSoup soup(content);
    const Mesh &mesh = content.mesh;
    std::vector<int> moved;
    for (int v = 0; v < static_cast<int>(mesh.n_vertices()); ++v) {
        if (sources[v] != v || !selected[v])
            continue;
        const int s = soup.vertexOf(v);
        soup.vertices[s].position = newPoints[v];
        moved.push_back(s);
    }
    std::vector<std::uint8_t> isMoved(soup.vertices.size(), 0);
    for (int s : moved)
        isMoved[s] = 1;
    for (size_t t = 0; t < soup.triangles.size(); ++t) {
        SoupTriangle &tri = soup.triangles[t];
        const int inside = isMoved[tri.corners[0].vertex] + isMoved[tri.corners[1].vertex] +
                           isMoved[tri.corners[2].vertex];
        if (inside == 0)
            continue;
        if (inside == 3) {
            std::swap(tri.corners[1], tri.corners[2]);
            if (similarity) {
                for (SoupCorner &c : tri.corners)
                    c.normal = turned(normalMatrix, c.normal);
                continue;
            }
        }
        soup.recomputeNormalsOf(static_cast<int>(t));
    }
    return soup.finish(text, moved);
}

} // namespace

Axis depthAxis(ReferenceView view)
{
    switch (view) {
    case ReferenceView::Front:
        return Axis::Z;
    case ReferenceView::Side:
        return Axis::X;
    case ReferenceView::Top:
        break;
    }
    return Axis::Y;
}

Eigen::Vector3d transformPivot(const DocumentContent &content, std::span<const int> vertices,
                               const TransformOptions &options)
{
    switch (options.pivot) {
    case TransformPivot::Origin:
        return Eigen::Vector3d::Zero();
    case TransformPivot::Point:
        return options.point;
    case TransformPivot::SelectionCentre:
        break;
    }
    const Mesh &mesh = content.mesh;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (int v : vertices) {
        if (v < 0 || v >= static_cast<int>(mesh.n_vertices()))
            continue;
        const Eigen::Vector3d p = toEigen(mesh.point(OpenMesh::VertexHandle(v)));
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return lo.allFinite() && hi.allFinite() ? Eigen::Vector3d(0.5 * (lo + hi))
                                            : Eigen::Vector3d::Zero();
}

namespace {

/// transformVertices() with the undo text made from the number of selected vertices.
template <typename Text>
MeshEditResult transform(const DocumentContent &content, std::span<const int> vertices,
                         const Eigen::Matrix3d &linear, const Eigen::Vector3d &translation,
                         const TransformOptions &options, Text makeText)
{
    const Mesh &mesh = content.mesh;
    const std::vector<int> sources = sourcesOf(mesh);
    int count = 0;
    const std::vector<std::uint8_t> selected = selectionMask(mesh, sources, vertices, &count);
    if (count == 0)
        return MeshEditResult::refused(Modelling::tr("Select the vertices to transform first."));
    const QString text = makeText(count);
    const Eigen::Vector3d pivot = transformPivot(content, vertices, options);
    if (!linear.allFinite() || !translation.allFinite() || !pivot.allFinite())
        return MeshEditResult::refused(Modelling::tr("The transform is not a finite number."));
    if (!std::isfinite(options.gridStep) || options.gridStep < 0.0)
        return MeshEditResult::refused(Modelling::tr("The grid step must be a positive number."));

    // New positions of the selected vertices (copies share their source's).
    const int vertexCount = static_cast<int>(mesh.n_vertices());
    std::vector<OpenMesh::Vec3f> newPoints(mesh.points(), mesh.points() + vertexCount);
    std::vector<std::uint8_t> moved(vertexCount, 0);
    for (int v = 0; v < vertexCount; ++v) {
        if (!selected[v] || sources[v] != v)
            continue;
        Eigen::Vector3d p = pivot + linear * (toEigen(newPoints[v]) - pivot) + translation;
        if (options.gridStep > 0.0) {
            for (int k = 0; k < 3; ++k) {
                if (options.snapAxes[k])
                    p[k] = std::round(p[k] / options.gridStep) * options.gridStep;
            }
        }
        const OpenMesh::Vec3f q = toVec(p);
        if (!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]))
            return MeshEditResult::refused(
                Modelling::tr("A vertex would be moved beyond the range of "
                              "coordinates a model can hold."));
        moved[v] = q != newPoints[v];
        newPoints[v] = q;
    }
    for (int v = 0; v < vertexCount; ++v) {
        if (sources[v] != v && selected[v]) {
            newPoints[v] = newPoints[sources[v]];
            moved[v] = moved[sources[v]];
        }
    }

    // Snapping moves each vertex on its own: then no triangle moves rigidly.
    const bool similarity = isSimilarity(linear) && options.gridStep == 0.0;
    const double det = linear.determinant();
    const Eigen::Matrix3d normalMatrix =
        similarity ? Eigen::Matrix3d(linear.inverse().transpose()) : Eigen::Matrix3d::Identity();
    if (det < 0.0)
        return mirroredEdit(content, sources, selected, newPoints, similarity, normalMatrix, text);

    // Classify the faces: untouched, moved rigidly with all three corners (normals turn), or
    // changed in shape (normals recomputed around each of its vertices).
    const int faceCount = static_cast<int>(mesh.n_faces());
    std::vector<std::array<int, 3>> triangles(faceCount);
    std::vector<std::uint8_t> smoothing(faceCount, 1);
    const auto faceSmoothing = meshprops::smoothingGroup(mesh);
    std::vector<std::uint8_t> faceKind(faceCount, 0); // 0 untouched, 1 rigid, 2 reshaped
    std::vector<std::uint8_t> recompute(vertexCount, 0);
    int collapsed = 0, firstCollapsed = -1;
    for (int f = 0; f < faceCount; ++f) {
        const auto h = cornersOf(mesh, OpenMesh::FaceHandle(f));
        int sel = 0, mov = 0;
        for (int k = 0; k < 3; ++k) {
            const int v = mesh.to_vertex_handle(h[k]).idx();
            triangles[f][k] = sources[v];
            sel += selected[v];
            mov += moved[v];
        }
        if (f < static_cast<int>(faceSmoothing.size()))
            smoothing[f] = faceSmoothing[f];
        if (mov == 0)
            continue;
        faceKind[f] = sel == 3 && similarity ? 1 : 2;
        if (faceKind[f] == 1)
            continue;
        for (int s : triangles[f])
            recompute[s] = 1;
        const auto &t = triangles[f];
        const auto oldPoint = [&](int s) { return mesh.point(OpenMesh::VertexHandle(s)); };
        if (isDegenerateTriangle(newPoints[t[0]], newPoints[t[1]], newPoints[t[2]]) &&
            !isDegenerateTriangle(oldPoint(t[0]), oldPoint(t[1]), oldPoint(t[2])) &&
            collapsed++ == 0)
            firstCollapsed = f;
    }
    if (collapsed > 0)
        return MeshEditResult::refused(collapseMessage(collapsed, firstCollapsed));

    MeshEditResult result;
    result.text = text;
    result.geometry = std::make_unique<GeometryPatch>();
    GeometryPatch &patch = *result.geometry;
    patch.vertexCount = vertexCount;
    patch.faceCount = faceCount;
    patch.halfedgeCount = static_cast<int>(mesh.n_halfedges());
    auto record = [](GeometryPatch::Vec3Change &change, int index, const OpenMesh::Vec3f &before,
                     const OpenMesh::Vec3f &after) {
        if (before == after)
            return;
        change.indices.push_back(index);
        change.before.push_back(before);
        change.after.push_back(after);
    };
    for (int v = 0; v < vertexCount; ++v) {
        if (moved[v])
            record(patch.points, v, mesh.point(OpenMesh::VertexHandle(v)), newPoints[v]);
    }

    // Corner normals: recomputed where shapes changed, turned on rigidly moved faces.
    std::vector<std::array<OpenMesh::Vec3f, 3>> normals(faceCount);
    const bool anyRecompute = std::find(recompute.begin(), recompute.end(), 1) != recompute.end();
    if (anyRecompute) {
        for (int f = 0; f < faceCount; ++f) {
            const auto h = cornersOf(mesh, OpenMesh::FaceHandle(f));
            for (int k = 0; k < 3; ++k)
                normals[f][k] = mesh.normal(h[k]);
        }
        smoothedCornerNormals(triangles, smoothing, newPoints, recompute, normals);
    }
    const bool turnNormals = similarity && !normalMatrix.isIdentity(0.0);
    // A face moved rigidly without turning (a translation) keeps every normal it has.
    auto faceChanges = [&](int f) { return faceKind[f] == 2 || (faceKind[f] == 1 && turnNormals); };
    std::vector<OpenMesh::Vec3f> faceNormals(faceCount);
    std::vector<std::uint8_t> vertexTouched(vertexCount, 0);
    for (int f = 0; f < faceCount; ++f) {
        const auto &t = triangles[f];
        const bool atRecompute =
            anyRecompute && (recompute[t[0]] || recompute[t[1]] || recompute[t[2]]);
        if (!faceChanges(f) && !atRecompute)
            continue;
        const auto h = cornersOf(mesh, OpenMesh::FaceHandle(f));
        for (int k = 0; k < 3; ++k) {
            const OpenMesh::Vec3f old = mesh.normal(h[k]);
            OpenMesh::Vec3f n = old;
            if (recompute[t[k]])
                n = normals[f][k];
            else if (faceKind[f] == 1 && turnNormals)
                n = turned(normalMatrix, old);
            record(patch.halfedgeNormals, h[k].idx(), old, n);
        }
        if (!faceChanges(f))
            continue;
        // The derived face and vertex normals (what OpenMesh's update_normals() would give).
        const OpenMesh::FaceHandle fh(f);
        const OpenMesh::Vec3f oldFaceNormal = mesh.normal(fh);
        faceNormals[f] = faceKind[f] == 1
                             ? turned(normalMatrix, oldFaceNormal)
                             : triangleNormal(newPoints[t[0]], newPoints[t[1]], newPoints[t[2]]);
        record(patch.faceNormals, f, oldFaceNormal, faceNormals[f]);
        for (int k = 0; k < 3; ++k)
            vertexTouched[mesh.to_vertex_handle(h[k]).idx()] = 1;
    }
    for (int v = 0; v < vertexCount; ++v) {
        if (!vertexTouched[v])
            continue;
        const OpenMesh::VertexHandle vh(v);
        OpenMesh::Vec3f sum(0, 0, 0);
        for (auto f : mesh.vf_range(vh))
            sum += faceChanges(f.idx()) ? faceNormals[f.idx()] : mesh.normal(f);
        const float length = sum.norm();
        record(patch.vertexNormals, v, mesh.normal(vh), length > 0.0f ? sum / length : sum);
    }
    for (int v = 0; v < vertexCount; ++v) {
        if (selected[v] && sources[v] == v)
            result.vertices.push_back(v);
    }
    return result;
}

/// The undo text `source` (with %n) for the number of vertices.
auto counted(const char *source)
{
    return [source](int count) { return Modelling::tr(source, nullptr, count); };
}

Eigen::Vector3d unit(Axis axis)
{
    return Eigen::Vector3d::Unit(static_cast<int>(axis));
}

} // namespace

MeshEditResult transformVertices(const DocumentContent &content, std::span<const int> vertices,
                                 const Eigen::Matrix3d &linear, const Eigen::Vector3d &translation,
                                 const TransformOptions &options, const QString &text)
{
    return transform(content, vertices, linear, translation, options,
                     [&text](int) { return text; });
}

MeshEditResult moveVertices(const DocumentContent &content, std::span<const int> vertices,
                            const Eigen::Vector3d &delta, const TransformOptions &options)
{
    return transform(content, vertices, Eigen::Matrix3d::Identity(), delta, options,
                     counted(QT_TRANSLATE_N_NOOP("Modelling", "Move %n vertex(es)")));
}

MeshEditResult rotateVertices(const DocumentContent &content, std::span<const int> vertices,
                              const Eigen::Vector3d &radians, const TransformOptions &options)
{
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(radians.z(), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(radians.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(radians.x(), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    return transform(content, vertices, r, Eigen::Vector3d::Zero(), options,
                     counted(QT_TRANSLATE_N_NOOP("Modelling", "Rotate %n vertex(es)")));
}

MeshEditResult scaleVertices(const DocumentContent &content, std::span<const int> vertices,
                             const Eigen::Vector3d &factors, const TransformOptions &options)
{
    return transform(content, vertices, factors.asDiagonal(), Eigen::Vector3d::Zero(), options,
                     counted(QT_TRANSLATE_N_NOOP("Modelling", "Scale %n vertex(es)")));
}

MeshEditResult mirrorVertices(const DocumentContent &content, std::span<const int> vertices,
                              Axis axis, const TransformOptions &options)
{
    const Eigen::Matrix3d m =
        Eigen::Matrix3d::Identity() - 2.0 * unit(axis) * unit(axis).transpose();
    return transform(content, vertices, m, Eigen::Vector3d::Zero(), options,
                     counted(QT_TRANSLATE_N_NOOP("Modelling", "Mirror %n vertex(es)")));
}

MeshEditResult flattenVertices(const DocumentContent &content, std::span<const int> vertices,
                               Axis axis, const TransformOptions &options)
{
    const Eigen::Matrix3d m = Eigen::Matrix3d::Identity() - unit(axis) * unit(axis).transpose();
    return transform(content, vertices, m, Eigen::Vector3d::Zero(), options,
                     counted(QT_TRANSLATE_N_NOOP("Modelling", "Flatten %n vertex(es)")));
}

MeshEditResult alignToSketchPlane(const DocumentContent &content, std::span<const int> vertices,
                                  ReferenceView view, double depth)
{
    const Eigen::Vector3d axis = unit(depthAxis(view));
    if (!std::isfinite(depth))
        return MeshEditResult::refused(
            Modelling::tr("The depth of the plane is not a finite number."));
    TransformOptions origin;
    origin.pivot = TransformPivot::Origin;
    return transform(
        content, vertices, Eigen::Matrix3d::Identity() - axis * axis.transpose(), depth * axis,
        origin,
        counted(QT_TRANSLATE_N_NOOP("Modelling", "Align %n vertex(es) to the sketch plane")));
}

MeshEditResult snapTogether(const DocumentContent &content, std::span<const int> vertices)
{
    // The mean of the distinct source vertices (a vertex listed twice counts once).
    const Mesh &mesh = content.mesh;
    const std::vector<int> sources = sourcesOf(mesh);
    std::vector<int> distinct;
    for (int v : vertices) {
        if (v >= 0 && v < static_cast<int>(mesh.n_vertices()))
            distinct.push_back(sources[v]);
    }
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    if (distinct.size() < 2)
        return MeshEditResult::refused(
            Modelling::tr("Select at least two vertices to snap together."));
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int v : distinct)
        mean += toEigen(mesh.point(OpenMesh::VertexHandle(v)));
    TransformOptions options;
    options.pivot = TransformPivot::Point;
    options.point = mean / double(distinct.size());
    return transform(content, distinct, Eigen::Matrix3d::Zero(), Eigen::Vector3d::Zero(), options,
                     counted(QT_TRANSLATE_N_NOOP("Modelling", "Snap %n vertices together")));
}

} // namespace marionette
