#include "selectionqueries.h"

#include "model/meshproperties.h"
#include "model/skininfluences.h"

#include <algorithm>
#include <numeric>

namespace marionette {

namespace {

/// Source vertex of every mesh vertex (corner copies point at their file vertex).
std::vector<int> sourceMap(const Mesh &mesh)
{
    const int n = static_cast<int>(mesh.n_vertices());
    const int sources = meshprops::sourceVertexCount(mesh);
    const std::span<const int> source = meshprops::sourceVertex(mesh);
    std::vector<int> map(n);
    for (int v = 0; v < n; ++v) {
        const int s = v >= sources && static_cast<size_t>(v) < source.size() ? source[v] : v;
        map[v] = s >= 0 && s < n ? s : v;
    }
    return map;
}

/// The three corners of every face, as source vertices.
std::vector<int> faceCorners(const Mesh &mesh, const std::vector<int> &sources)
{
    std::vector<int> corners;
    corners.reserve(3 * mesh.n_faces());
    for (const auto face : mesh.faces()) {
        int k = 0;
        for (const auto v : mesh.fv_range(face)) {
            if (k++ < 3)
                corners.push_back(sources[v.idx()]);
        }
        for (; k < 3; ++k)
            corners.push_back(corners.back());
    }
    return corners;
}

std::vector<char> mark(size_t count, std::span<const int> items)
{
    std::vector<char> marked(count, 0);
    for (int i : items) {
        if (i >= 0 && static_cast<size_t>(i) < count)
            marked[i] = 1;
    }
    return marked;
}

std::vector<int> marked(const std::vector<char> &flags)
{
    std::vector<int> out;
    for (size_t i = 0; i < flags.size(); ++i) {
        if (flags[i])
            out.push_back(static_cast<int>(i));
    }
    return out;
}

/// Marks of source vertices only (corner copies are never listed themselves).
std::vector<int> markedSources(const std::vector<char> &flags, const std::vector<int> &sources)
{
    std::vector<int> out;
    for (size_t i = 0; i < flags.size(); ++i) {
        if (flags[i] && sources[i] == static_cast<int>(i))
            out.push_back(static_cast<int>(i));
    }
    return out;
}

/// Union-find over vertex ids: parts of the mesh connected through faces.
class Components
{
public:
    explicit Components(size_t n) : m_parent(n) { std::iota(m_parent.begin(), m_parent.end(), 0); }
    int find(int x)
    {
        while (m_parent[x] != x)
            x = m_parent[x] = m_parent[m_parent[x]];
        return x;
    }
    void unite(int a, int b) { m_parent[find(a)] = find(b); }

private:
    std::vector<int> m_parent;
};

Components vertexComponents(const Mesh &mesh, const std::vector<int> &corners)
{
    Components parts(mesh.n_vertices());
    for (size_t f = 0; 3 * f + 2 < corners.size(); ++f) {
        parts.unite(corners[3 * f], corners[3 * f + 1]);
        parts.unite(corners[3 * f], corners[3 * f + 2]);
    }
    return parts;
}

/// Where a model point lands in view pixels; false when it is behind the camera.
bool projectToPixel(const SelectionView &view, const float *p, Eigen::Vector2d *pixel)
{
    const Eigen::Vector4d clip = view.viewProjection * Eigen::Vector4d(p[0], p[1], p[2], 1.0);
    if (!(clip.w() > 1e-12))
        return false;
    const double x = clip.x() / clip.w();
    const double y = clip.y() / clip.w();
    *pixel = {(x + 1.0) * 0.5 * view.size.x(), (1.0 - y) * 0.5 * view.size.y()};
    return true;
}

/// Per drawn triangle: does it face the camera? Counter-clockwise on screen is the front (the
/// OpenGL convention the views draw with); screen space works for both kinds of camera.
std::vector<char> frontFacing(std::span<const float> positions,
                              std::span<const std::uint32_t> triangles, const SelectionView &view)
{
    const size_t count = triangles.size() / 3;
    std::vector<char> front(count, 1);
    if (!view.ignoreBackFaces)
        return front;
    const size_t vertices = positions.size() / 3;
    for (size_t t = 0; t < count; ++t) {
        Eigen::Vector2d s[3];
        bool ok = true;
        for (int k = 0; k < 3 && ok; ++k) {
            const size_t v = triangles[3 * t + k];
            ok = v < vertices && projectToPixel(view, &positions[3 * v], &s[k]);
        }
        // y grows downwards in pixels: counter-clockwise in NDC is clockwise here.
        const double area =
            (s[1] - s[0]).x() * (s[2] - s[0]).y() - (s[1] - s[0]).y() * (s[2] - s[0]).x();
        front[t] = ok && area < 0.0;
    }
    return front;
}

} // namespace

std::vector<int> grownVertices(const Mesh &mesh, std::span<const int> selected)
{
    const std::vector<int> sources = sourceMap(mesh);
    const std::vector<int> corners = faceCorners(mesh, sources);
    const std::vector<char> in = mark(mesh.n_vertices(), selected);
    std::vector<char> out = in;
    for (size_t f = 0; 3 * f + 2 < corners.size(); ++f) {
        const int *c = &corners[3 * f];
        if (in[c[0]] || in[c[1]] || in[c[2]])
            out[c[0]] = out[c[1]] = out[c[2]] = 1;
    }
    return markedSources(out, sources);
}

std::vector<int> shrunkVertices(const Mesh &mesh, std::span<const int> selected)
{
    const std::vector<int> sources = sourceMap(mesh);
    const std::vector<int> corners = faceCorners(mesh, sources);
    const std::vector<char> in = mark(mesh.n_vertices(), selected);
    std::vector<char> out = in;
    for (size_t f = 0; 3 * f + 2 < corners.size(); ++f) {
        const int *c = &corners[3 * f];
        if (!(in[c[0]] && in[c[1]] && in[c[2]]))
            out[c[0]] = out[c[1]] = out[c[2]] = 0;
    }
    return markedSources(out, sources);
}

std::vector<int> linkedVertices(const Mesh &mesh, std::span<const int> seeds)
{
    const std::vector<int> sources = sourceMap(mesh);
    const std::vector<int> corners = faceCorners(mesh, sources);
    Components parts = vertexComponents(mesh, corners);
    std::vector<char> seedParts(mesh.n_vertices(), 0);
    for (int v : seeds) {
        if (v >= 0 && static_cast<size_t>(v) < sources.size())
            seedParts[parts.find(sources[v])] = 1;
    }
    std::vector<int> out;
    for (size_t v = 0; v < sources.size(); ++v) {
        if (sources[v] == static_cast<int>(v) && seedParts[parts.find(static_cast<int>(v))])
            out.push_back(static_cast<int>(v));
    }
    return out;
}

std::vector<int> grownFaces(const Mesh &mesh, std::span<const int> selected)
{
    const std::vector<int> sources = sourceMap(mesh);
    const std::vector<int> corners = faceCorners(mesh, sources);
    const std::vector<char> faces = mark(mesh.n_faces(), selected);
    std::vector<char> touched(mesh.n_vertices(), 0);
    for (size_t f = 0; f < faces.size(); ++f) {
        if (faces[f])
            touched[corners[3 * f]] = touched[corners[3 * f + 1]] = touched[corners[3 * f + 2]] = 1;
    }
    std::vector<char> out = faces;
    for (size_t f = 0; f < faces.size(); ++f) {
        const int *c = &corners[3 * f];
        if (touched[c[0]] || touched[c[1]] || touched[c[2]])
            out[f] = 1;
    }
    return marked(out);
}

std::vector<int> shrunkFaces(const Mesh &mesh, std::span<const int> selected)
{
    const std::vector<int> sources = sourceMap(mesh);
    const std::vector<int> corners = faceCorners(mesh, sources);
    const std::vector<char> faces = mark(mesh.n_faces(), selected);
    std::vector<char> border(mesh.n_vertices(), 0);
    for (size_t f = 0; f < faces.size(); ++f) {
        if (!faces[f])
            border[corners[3 * f]] = border[corners[3 * f + 1]] = border[corners[3 * f + 2]] = 1;
    }
    std::vector<char> out = faces;
    for (size_t f = 0; f < faces.size(); ++f) {
        const int *c = &corners[3 * f];
        if (border[c[0]] || border[c[1]] || border[c[2]])
            out[f] = 0;
    }
    return marked(out);
}

std::vector<int> linkedFaces(const Mesh &mesh, std::span<const int> seeds)
{
    const std::vector<int> sources = sourceMap(mesh);
    const std::vector<int> corners = faceCorners(mesh, sources);
    Components parts = vertexComponents(mesh, corners);
    const size_t faceCount = corners.size() / 3;
    std::vector<char> seedParts(mesh.n_vertices(), 0);
    for (int f : seeds) {
        if (f >= 0 && static_cast<size_t>(f) < faceCount)
            seedParts[parts.find(corners[3 * f])] = 1;
    }
    std::vector<int> out;
    for (size_t f = 0; f < faceCount; ++f) {
        if (seedParts[parts.find(corners[3 * f])])
            out.push_back(static_cast<int>(f));
    }
    return out;
}

std::vector<int> verticesOfFaces(const Mesh &mesh, std::span<const int> faces)
{
    const std::vector<int> sources = sourceMap(mesh);
    const std::vector<int> corners = faceCorners(mesh, sources);
    const size_t faceCount = corners.size() / 3;
    std::vector<char> out(mesh.n_vertices(), 0);
    for (int f : faces) {
        if (f >= 0 && static_cast<size_t>(f) < faceCount)
            out[corners[3 * f]] = out[corners[3 * f + 1]] = out[corners[3 * f + 2]] = 1;
    }
    return markedSources(out, sources);
}

std::vector<int> facesOfVertices(const Mesh &mesh, std::span<const int> vertices)
{
    const std::vector<int> sources = sourceMap(mesh);
    const std::vector<int> corners = faceCorners(mesh, sources);
    std::vector<char> in(mesh.n_vertices(), 0);
    for (int v : vertices) {
        if (v >= 0 && static_cast<size_t>(v) < sources.size())
            in[sources[v]] = 1;
    }
    std::vector<int> out;
    for (size_t f = 0; 3 * f + 2 < corners.size(); ++f) {
        if (in[corners[3 * f]] && in[corners[3 * f + 1]] && in[corners[3 * f + 2]])
            out.push_back(static_cast<int>(f));
    }
    return out;
}

std::vector<int> verticesInfluencedBy(const Mesh &mesh, JointId joint, float threshold)
{
    const std::span<const SkinInfluences> weights = meshprops::weights(mesh);
    const size_t sources = std::min<size_t>(meshprops::sourceVertexCount(mesh), weights.size());
    std::vector<int> out;
    for (size_t v = 0; v < sources; ++v) {
        const float w = weights[v].weightOf(joint);
        if (w > 0.0f && w >= threshold)
            out.push_back(static_cast<int>(v));
    }
    return out;
}

std::vector<int> verticesInRegion(const Mesh &mesh, std::span<const float> positions,
                                  std::span<const std::uint32_t> triangles,
                                  const SelectionView &view, const QPolygonF &region)
{
    const size_t count = std::min<size_t>(positions.size() / 3, mesh.n_vertices());
    std::vector<char> visible(count, view.ignoreBackFaces ? 0 : 1);
    if (view.ignoreBackFaces) {
        const std::vector<char> front = frontFacing(positions, triangles, view);
        for (size_t t = 0; t < front.size(); ++t) {
            if (!front[t])
                continue;
            for (int k = 0; k < 3; ++k) {
                if (triangles[3 * t + k] < count)
                    visible[triangles[3 * t + k]] = 1;
            }
        }
    }
    const QRectF bounds = region.boundingRect();
    const std::vector<int> sources = sourceMap(mesh);
    std::vector<char> hit(mesh.n_vertices(), 0);
    for (size_t v = 0; v < count; ++v) {
        Eigen::Vector2d pixel;
        if (!visible[v] || !projectToPixel(view, &positions[3 * v], &pixel))
            continue;
        const QPointF point(pixel.x(), pixel.y());
        if (bounds.contains(point) && region.containsPoint(point, Qt::OddEvenFill))
            hit[sources[v]] = 1;
    }
    return markedSources(hit, sources);
}

std::vector<int> facesInRegion(std::span<const float> positions,
                               std::span<const std::uint32_t> triangles, const SelectionView &view,
                               const QPolygonF &region)
{
    const std::vector<char> front = frontFacing(positions, triangles, view);
    const size_t vertices = positions.size() / 3;
    const QRectF bounds = region.boundingRect();
    std::vector<int> out;
    for (size_t t = 0; t < front.size(); ++t) {
        if (!front[t])
            continue;
        float centre[3] = {0, 0, 0};
        bool ok = true;
        for (int k = 0; k < 3; ++k) {
            const size_t v = triangles[3 * t + k];
            ok = ok && v < vertices;
            for (int a = 0; a < 3 && ok; ++a)
                centre[a] += positions[3 * v + a] / 3.0f;
        }
        Eigen::Vector2d pixel;
        if (!ok || !projectToPixel(view, centre, &pixel))
            continue;
        const QPointF point(pixel.x(), pixel.y());
        if (bounds.contains(point) && region.containsPoint(point, Qt::OddEvenFill))
            out.push_back(static_cast<int>(t));
    }
    return out;
}

int vertexAtPixel(const Mesh &mesh, std::span<const float> positions,
                  std::span<const std::uint32_t> triangles, const SelectionView &view,
                  const Eigen::Vector2d &pixel, double maxPixels)
{
    const QRectF box(pixel.x() - maxPixels, pixel.y() - maxPixels, 2 * maxPixels, 2 * maxPixels);
    const std::vector<int> candidates =
        verticesInRegion(mesh, positions, triangles, view, QPolygonF(box));
    int best = -1;
    double bestDistance = maxPixels;
    for (int v : candidates) {
        Eigen::Vector2d at;
        if (!projectToPixel(view, &positions[3 * static_cast<size_t>(v)], &at))
            continue;
        const double d = (at - pixel).norm();
        if (d <= bestDistance) {
            bestDistance = d;
            best = v;
        }
    }
    return best;
}

} // namespace marionette
