#include "placeatorigin.h"

#include "hanimfitter.h"
#include "hanimtemplate.h"
#include "meshslicer.h"
#include "mirrorsymmetry.h"

#include <Eigen/Eigenvalues>
#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace marionette {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

/// "+Y", "−Z" for a coordinate axis, "(x, y, z)" otherwise.
QString axisLabel(const Vector3d &v)
{
    for (int a = 0; a < 3; ++a) {
        if (std::abs(std::abs(v[a]) - 1.0) < 1e-9) {
            const char *names[] = {"X", "Y", "Z"};
            return QStringLiteral("%1%2").arg(v[a] > 0 ? QStringLiteral("+") : QStringLiteral("−"),
                                              QLatin1String(names[a]));
        }
    }
    return QStringLiteral("(%1, %2, %3)")
        .arg(v.x(), 0, 'f', 3)
        .arg(v.y(), 0, 'f', 3)
        .arg(v.z(), 0, 'f', 3);
}

/// Area-weighted covariance of the triangle centroids (robust to uneven tessellation).
Matrix3d covariance(const MeshSlicer &mesh, Vector3d *mean)
{
    double area = 0.0;
    Vector3d sum = Vector3d::Zero();
    Matrix3d second = Matrix3d::Zero();
    // A humanoid's principal axes need no million triangles: a regular subsample will do.
    const size_t stride = std::max<size_t>(1, mesh.triangles().size() / 200000);
    for (size_t i = 0; i < mesh.triangles().size(); i += stride) {
        const auto &t = mesh.triangles()[i];
        const Vector3d a = mesh.points()[t[0]].cast<double>();
        const Vector3d b = mesh.points()[t[1]].cast<double>();
        const Vector3d c = mesh.points()[t[2]].cast<double>();
        const double w = 0.5 * (b - a).cross(c - a).norm();
        const Vector3d centroid = (a + b + c) / 3.0;
        area += w;
        sum += w * centroid;
        second += w * centroid * centroid.transpose();
    }
    if (!(area > 0.0)) {
        *mean = Vector3d::Zero();
        return Matrix3d::Identity();
    }
    *mean = sum / area;
    return second / area - (*mean) * mean->transpose();
}

/// Snaps a unit vector to the nearest signed coordinate axis when within ~10°.
bool snapToAxis(Vector3d *v)
{
    int best = 0;
    for (int a = 1; a < 3; ++a) {
        if (std::abs((*v)[a]) > std::abs((*v)[best]))
            best = a;
    }
    if (std::abs((*v)[best]) < std::cos(10.0 / 180.0 * 3.14159265358979))
        return false;
    const double sign = (*v)[best] > 0 ? 1.0 : -1.0;
    *v = Vector3d::Zero();
    (*v)[best] = sign;
    return true;
}

/// Pieces of a section that matter: at least 15 % of the largest's outline, and not nested in
/// another piece (inner parts such as a neck inside a head, eyes, teeth).
std::vector<MeshSection::Cluster> significant(std::vector<MeshSection::Cluster> clusters)
{
    if (clusters.empty())
        return clusters;
    const float largest = clusters.front().length;
    std::vector<MeshSection::Cluster> kept;
    for (const MeshSection::Cluster &c : clusters) {
        if (c.length < 0.15f * largest)
            continue;
        const bool nested = std::any_of(
            kept.begin(), kept.end(), [&](const auto &outer) { return outer.box.contains(c.box); });
        if (!nested)
            kept.push_back(c);
    }
    return kept;
}

/// Toes-ahead score along section coordinate `c` (0 = u = z, 1 = v = x in a horizontal section):
/// how much further the feet reach past the shins' centre one way than the other.
double feetScore(const std::vector<MeshSection::Cluster> &feet,
                 const std::vector<MeshSection::Cluster> &shins, int c)
{
    double score = 0.0;
    for (size_t i = 0; i < std::min<size_t>(feet.size(), 2); ++i) {
        const MeshSection::Cluster &f = feet[i];
        const MeshSection::Cluster *nearest = nullptr;
        for (const MeshSection::Cluster &s : shins) {
            if (!nearest || (s.centroid - f.centroid).squaredNorm() <
                                (nearest->centroid - f.centroid).squaredNorm())
                nearest = &s;
        }
        if (nearest)
            score += f.box.max()[c] + f.box.min()[c] - 2.0 * nearest->centroid[c];
    }
    return score;
}

struct Orientation
{
    Matrix3d rotation = Matrix3d::Identity(); // rows: left (+X), up (+Y), front (+Z)
    bool frontFromFeet = false;
    QStringList notes;
};

Orientation findOrientation(MeshSlicer &mesh)
{
    Orientation o;
    Vector3d mean;
    const Matrix3d cov = covariance(mesh, &mean);
    const Eigen::SelfAdjointEigenSolver<Matrix3d> eigen(cov);
    // Up = the direction of largest spread (a standing figure is taller than it is wide, and its
    // legs and trunk carry most of its surface even when the arms are spread); left-right = the
    // next (shoulders and arms are wider than the body is deep).
    Vector3d up = eigen.eigenvectors().col(2);
    Vector3d side = eigen.eigenvectors().col(1);
    Vector3d upSnapped = up, sideSnapped = side;
    if (snapToAxis(&upSnapped) && snapToAxis(&sideSnapped) && upSnapped.dot(sideSnapped) == 0.0) {
        up = upSnapped;
        side = sideSnapped;
    } else {
        side = (side - side.dot(up) * up).normalized();
        o.notes << QCoreApplication::translate(
            "PlaceAtOrigin",
            "The mesh is not aligned with its coordinate axes: its principal axes were "
            "used.");
    }
    Matrix3d r;
    r.row(0) = side.transpose();
    r.row(1) = up.transpose();
    r.row(2) = side.cross(up).transpose();
    mesh.transform(r.cast<float>(), Eigen::Vector3f::Zero());

    const auto sectionAt = [&](double fraction) {
        const float y0 = mesh.bounds().min().y(), y1 = mesh.bounds().max().y();
        return mesh.section(1, y0 + float(fraction) * (y1 - y0));
    };
    const float height = mesh.bounds().sizes().y();
    const float cell = 0.01f * height;

    // Up sign: two legs at the bottom, one head at the top; failing that, the feet's footprint
    // is larger than the top of the head.
    const auto bottom = significant(sectionAt(0.05).clusters(cell));
    const auto top = significant(sectionAt(0.95).clusters(cell));
    bool flip = false;
    if (bottom.size() == 2 && top.size() == 1) {
        flip = false;
    } else if (top.size() == 2 && bottom.size() == 1) {
        flip = true;
    } else {
        const auto length = [](const MeshSection &s) {
            double l = 0.0;
            for (size_t i = 0; i < s.from.size(); ++i)
                l += (s.to[i] - s.from[i]).norm();
            return l;
        };
        const double lb = length(sectionAt(0.03)), lt = length(sectionAt(0.97));
        flip = lt > 1.2 * lb;
        o.notes << QCoreApplication::translate(
            "PlaceAtOrigin",
            "Up direction from the footprint size (no clear two legs / one head).");
    }
    if (flip) {
        const Matrix3d f = Eigen::Vector3d(-1, -1, 1).asDiagonal();
        mesh.transform(f.cast<float>(), Eigen::Vector3f::Zero());
        r = f * r;
    }

    // Front: the feet stick out forwards of the shins (toes ahead, short heels).
    const auto feet = significant(sectionAt(0.02).clusters(cell));
    const auto shins = significant(sectionAt(0.10).clusters(cell));
    const double scoreZ = feetScore(feet, shins, 0) / height;
    const double scoreX = feetScore(feet, shins, 1) / height;
    constexpr double kClear = 0.02;
    Matrix3d turn = Matrix3d::Identity();
    if (std::abs(scoreX) > 2.0 * std::abs(scoreZ) && std::abs(scoreX) > kClear) {
        // The feet point along X: the wider horizontal axis was not left-right. Turn by ±90°
        // about Y so the toes point to +Z.
        turn << 0, 0, (scoreX > 0 ? -1 : 1), 0, 1, 0, (scoreX > 0 ? 1 : -1), 0, 0;
        o.frontFromFeet = true;
    } else if (std::abs(scoreZ) > kClear) {
        if (scoreZ < 0)
            turn = Eigen::Vector3d(-1, 1, -1).asDiagonal();
        o.frontFromFeet = true;
    } else {
        o.notes << QCoreApplication::translate(
            "PlaceAtOrigin",
            "No clear front from the feet: the mesh's own facing direction was kept.");
    }
    if (!turn.isIdentity()) {
        mesh.transform(turn.cast<float>(), Eigen::Vector3f::Zero());
        r = turn * r;
    }
    o.rotation = r;
    return o;
}

PlaceAtOriginResult fail(const QString &message)
{
    PlaceAtOriginResult r;
    r.ok = false;
    r.error = message;
    return r;
}

} // namespace

PlaceAtOriginResult placeAtOrigin(const Mesh &mesh, const Rig &rig, double rigHeight,
                                  const PlaceAtOriginOptions &options)
{
    if (mesh.n_faces() == 0)
        return fail(QCoreApplication::translate("PlaceAtOrigin", "The mesh has no triangles."));
    if (!(rigHeight > 0.0) || !std::isfinite(rigHeight))
        return fail(QCoreApplication::translate(
            "PlaceAtOrigin", "The template height must be a positive number of metres."));

    std::vector<Eigen::Vector3f> points(mesh.n_vertices());
    for (size_t i = 0; i < points.size(); ++i) {
        const auto &p = mesh.point(OpenMesh::VertexHandle(int(i)));
        points[i] = Eigen::Vector3f(p[0], p[1], p[2]);
        if (!points[i].allFinite())
            return fail(QCoreApplication::translate(
                "PlaceAtOrigin",
                "The mesh has a vertex with a coordinate that is not a finite number."));
    }
    std::vector<std::array<int, 3>> triangles;
    triangles.reserve(mesh.n_faces());
    for (const auto face : mesh.faces()) {
        std::array<int, 3> t{};
        int k = 0;
        for (const auto v : mesh.fv_range(face)) {
            if (k < 3)
                t[k] = v.idx();
            ++k;
        }
        if (k == 3)
            triangles.push_back(t);
    }
    MeshSlicer slicer(std::move(points), std::move(triangles));
    const double extent = slicer.bounds().sizes().maxCoeff();
    if (!(extent > 0.0))
        return fail(QCoreApplication::translate(
            "PlaceAtOrigin", "The mesh is flat or a single point: it has no height."));

    PlaceAtOriginResult result;
    const Orientation orientation = findOrientation(slicer);
    result.notes << orientation.notes;
    result.frontFromFeet = orientation.frontFromFeet;
    result.meshUp = orientation.rotation.row(1).transpose();
    result.meshFront = orientation.rotation.row(2).transpose();
    result.notes << QCoreApplication::translate(
                        "PlaceAtOrigin", "Up is the mesh's %1 direction, front its %2 direction.")
                        .arg(axisLabel(result.meshUp), axisLabel(result.meshFront));

    // Feet on y = 0, centred between the feet (the two largest pieces of a section just above
    // the soles; one piece when the feet touch).
    const float height = slicer.bounds().sizes().y();
    const float floorY = slicer.bounds().min().y();
    const auto feet =
        significant(slicer.section(1, floorY + 0.02f * height).clusters(0.01f * height));
    Eigen::Vector2f between = Eigen::Vector2f::Zero(); // (z, x)
    if (feet.size() >= 2)
        between = 0.5f * (feet[0].centroid + feet[1].centroid);
    else if (feet.size() == 1)
        between = feet[0].centroid;
    Vector3d shift(-between.y(), -floorY, -between.x());
    // A mirror-symmetric figure (within 0.2 % of its height, a few millimetres) gets its mirror
    // plane as x = 0, and the fit mirrors one side onto the other.
    const MirrorPlane mirror = findMirrorPlaneX(slicer.points(), 0.002 * height);
    if (mirror.symmetric)
        shift.x() = -mirror.x;
    double scale = 1.0;
    if (options.scaleToMetres) {
        const double target =
            options.targetHeightMetres > 0.0 ? options.targetHeightMetres : rigHeight;
        scale = target / height;
        result.notes << QCoreApplication::translate("PlaceAtOrigin",
                                                    "Scaled by %1 to a height of %2 m.")
                            .arg(scale, 0, 'g', 6)
                            .arg(target);
    }
    result.scale = scale;
    result.height = scale * height;
    result.transform.setIdentity();
    result.transform.topLeftCorner<3, 3>() = scale * orientation.rotation;
    result.transform.topRightCorner<3, 1>() = scale * shift;
    slicer.transform(Eigen::Matrix3f::Identity() * float(scale), (scale * shift).cast<float>());

    HanimFitter fitter(slicer, rig, result.height / rigHeight);
    fitter.setMirrorSymmetric(mirror.symmetric);
    if (options.fitJoints)
        fitter.fit();
    result.rig = fitter.fittedRig();
    result.armAngleDegrees[0] = fitter.armAngleDegrees(0);
    result.armAngleDegrees[1] = fitter.armAngleDegrees(1);
    result.notes << fitter.notes();
    result.ok = true;
    return result;
}

PlaceAtOriginResult placeAtOrigin(const Mesh &mesh, const HanimTemplate &hanimTemplate,
                                  const PlaceAtOriginOptions &options)
{
    return placeAtOrigin(mesh, hanimTemplate.toRig(), hanimTemplate.height, options);
}

} // namespace marionette
