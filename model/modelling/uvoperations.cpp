#include "uvoperations.h"

#include "modellingtr.h"

#include "model/documentcontent.h"

#include <Eigen/Geometry>
#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>

namespace marionette {

namespace {

OpenMesh::HalfedgeHandle cornerHalfedge(const Mesh &mesh, const FaceCorner &c)
{
    OpenMesh::HalfedgeHandle h = mesh.halfedge_handle(OpenMesh::FaceHandle(c.face));
    for (int k = 0; k < c.corner; ++k)
        h = mesh.next_halfedge_handle(h);
    return h;
}

/// The valid corners, each once.
std::vector<FaceCorner> validCorners(const Mesh &mesh, std::span<const FaceCorner> corners)
{
    std::vector<FaceCorner> out;
    for (const FaceCorner &c : corners) {
        if (c.face >= 0 && c.face < static_cast<int>(mesh.n_faces()) && c.corner >= 0 &&
            c.corner < 3 && std::find(out.begin(), out.end(), c) == out.end())
            out.push_back(c);
    }
    return out;
}

Eigen::Vector2d uvCentre(const Mesh &mesh, const std::vector<FaceCorner> &corners)
{
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (const FaceCorner &c : corners) {
        const auto t = mesh.texcoord2D(cornerHalfedge(mesh, c));
        lo = lo.cwiseMin(Eigen::Vector2d(t[0], t[1]));
        hi = hi.cwiseMax(Eigen::Vector2d(t[0], t[1]));
    }
    return 0.5 * (lo + hi);
}

} // namespace

std::vector<FaceCorner> cornersOfFaces(const DocumentContent &content, std::span<const int> faces)
{
    std::vector<FaceCorner> out;
    for (int f : faces) {
        if (f < 0 || f >= static_cast<int>(content.mesh.n_faces()))
            continue;
        for (int k = 0; k < 3; ++k)
            out.push_back({f, k});
    }
    return validCorners(content.mesh, out);
}

MeshEditResult projectUvsFromView(const DocumentContent &content, std::span<const int> faces,
                                  ReferenceView view)
{
    const std::vector<FaceCorner> corners = cornersOfFaces(content, faces);
    if (corners.empty())
        return MeshEditResult::refused(Modelling::tr("Select the faces to map first."));
    // The view's screen axes, as the editor's cameras have them: front (x, y), side (z, y),
    // top (x, −z).
    const Mesh &mesh = content.mesh;
    auto screen = [view](const OpenMesh::Vec3f &p) {
        switch (view) {
        case ReferenceView::Front:
            return Eigen::Vector2d(p[0], p[1]);
        case ReferenceView::Side:
            return Eigen::Vector2d(p[2], p[1]);
        case ReferenceView::Top:
            break;
        }
        return Eigen::Vector2d(p[0], -p[2]);
    };
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (const FaceCorner &c : corners) {
        const Eigen::Vector2d s =
            screen(mesh.point(mesh.to_vertex_handle(cornerHalfedge(mesh, c))));
        lo = lo.cwiseMin(s);
        hi = hi.cwiseMax(s);
    }
    const Eigen::Vector2d extent = hi - lo;
    if (!(extent.x() > 0.0) || !(extent.y() > 0.0))
        return MeshEditResult::refused(
            Modelling::tr("The selected faces are edge-on in this view; project "
                          "them from a view that shows them."));
    MeshEditResult result =
        MeshEditResult::copyOf(content, Modelling::tr("Project %n face(s) from the view", nullptr,
                                                      static_cast<int>(corners.size() / 3)));
    Mesh &out = result.part->mesh;
    bool changed = false;
    for (const FaceCorner &c : corners) {
        const OpenMesh::HalfedgeHandle h = cornerHalfedge(out, c);
        const Eigen::Vector2d s = screen(out.point(out.to_vertex_handle(h)));
        const OpenMesh::Vec2f t(float((s.x() - lo.x()) / extent.x()),
                                float((hi.y() - s.y()) / extent.y()));
        changed = changed || t != out.texcoord2D(h);
        out.set_texcoord2D(h, t);
        result.faces.push_back(c.face);
    }
    if (!changed)
        return {};
    result.faces.erase(std::unique(result.faces.begin(), result.faces.end()), result.faces.end());
    return result;
}

MeshEditResult transformUvs(const DocumentContent &content, std::span<const FaceCorner> corners,
                            const Eigen::Matrix2d &linear, const Eigen::Vector2d &translation,
                            const QString &text)
{
    const std::vector<FaceCorner> valid = validCorners(content.mesh, corners);
    if (valid.empty())
        return MeshEditResult::refused(
            Modelling::tr("Select the texture coordinates to change first."));
    if (!linear.allFinite() || !translation.allFinite())
        return MeshEditResult::refused(Modelling::tr("The transform is not a finite number."));
    MeshEditResult result = MeshEditResult::copyOf(content, text);
    Mesh &out = result.part->mesh;
    bool changed = false;
    for (const FaceCorner &c : valid) {
        const OpenMesh::HalfedgeHandle h = cornerHalfedge(out, c);
        const auto t = out.texcoord2D(h);
        const Eigen::Vector2d u = linear * Eigen::Vector2d(t[0], t[1]) + translation;
        const OpenMesh::Vec2f next(float(u.x()), float(u.y()));
        if (!std::isfinite(next[0]) || !std::isfinite(next[1]))
            return MeshEditResult::refused(
                Modelling::tr("A texture coordinate would not be a finite number."));
        changed = changed || next != t;
        out.set_texcoord2D(h, next);
    }
    if (!changed)
        return {};
    for (const FaceCorner &c : valid)
        result.faces.push_back(c.face);
    std::sort(result.faces.begin(), result.faces.end());
    result.faces.erase(std::unique(result.faces.begin(), result.faces.end()), result.faces.end());
    return result;
}

MeshEditResult moveUvs(const DocumentContent &content, std::span<const FaceCorner> corners,
                       const Eigen::Vector2d &delta)
{
    return transformUvs(content, corners, Eigen::Matrix2d::Identity(), delta,
                        Modelling::tr("Move texture coordinates"));
}

MeshEditResult scaleUvs(const DocumentContent &content, std::span<const FaceCorner> corners,
                        const Eigen::Vector2d &factors)
{
    const Eigen::Vector2d c = uvCentre(content.mesh, validCorners(content.mesh, corners));
    const Eigen::Matrix2d s = factors.asDiagonal();
    return transformUvs(content, corners, s, c - s * c, Modelling::tr("Scale texture coordinates"));
}

MeshEditResult rotateUvs(const DocumentContent &content, std::span<const FaceCorner> corners,
                         double radians)
{
    const Eigen::Vector2d c = uvCentre(content.mesh, validCorners(content.mesh, corners));
    // t runs down the image: counter-clockwise on the image is clockwise in (u, t).
    const Eigen::Matrix2d r = Eigen::Rotation2Dd(-radians).toRotationMatrix();
    return transformUvs(content, corners, r, c - r * c,
                        Modelling::tr("Rotate texture coordinates"));
}

} // namespace marionette
