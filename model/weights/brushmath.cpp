#include "brushmath.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace marionette {

double brushFalloff(BrushFalloff falloff, double distance, double radius)
{
    if (!(radius > 0.0) || !(distance < radius) || !std::isfinite(distance))
        return 0.0;
    const double p = 1.0 - std::max(distance, 0.0) / radius;
    switch (falloff) {
    case BrushFalloff::Smooth:
        return 3.0 * p * p - 2.0 * p * p * p;
    case BrushFalloff::Sphere:
        return std::sqrt(std::max(2.0 * p - p * p, 0.0));
    case BrushFalloff::Linear:
        return p;
    case BrushFalloff::Sharp:
        return p * p;
    case BrushFalloff::Constant:
        return 1.0;
    }
    return 0.0;
}

namespace {

float mix(float weight, float target, float alpha)
{
    const float a = std::min(alpha, 1.0f);
    return target * a + weight * (1.0f - a);
}

} // namespace

float blendWeight(BrushMode mode, float weight, float target, float alpha, bool invert)
{
    if (invert) {
        switch (mode) {
        case BrushMode::Mix:
            target = 1.0f - target;
            break;
        case BrushMode::Add:
            mode = BrushMode::Subtract;
            break;
        case BrushMode::Subtract:
            mode = BrushMode::Add;
            break;
        case BrushMode::Lighten:
            mode = BrushMode::Darken;
            break;
        case BrushMode::Darken:
            mode = BrushMode::Lighten;
            break;
        case BrushMode::Blur:
            break;
        }
    }
    float result = weight;
    switch (mode) {
    case BrushMode::Mix:
    case BrushMode::Blur:
        result = mix(weight, target, alpha);
        break;
    case BrushMode::Add:
        result = weight + target * alpha;
        break;
    case BrushMode::Subtract:
        result = weight - target * alpha;
        break;
    case BrushMode::Lighten:
        result = weight < target ? mix(weight, target, alpha) : weight;
        break;
    case BrushMode::Darken:
        result = weight > target ? mix(weight, target, alpha) : weight;
        break;
    }
    return std::clamp(result, 0.0f, 1.0f);
}

float clampMonotonic(float start, float current, float painted)
{
    if (painted < start)
        return std::min(painted, current);
    if (painted > start)
        return std::max(painted, current);
    return painted;
}

std::optional<double> brushWorldRadius(double pixelRadius, const Eigen::Matrix4d &viewProjection,
                                       double viewportWidth, double viewportHeight,
                                       const Eigen::Vector3d &hitPoint)
{
    if (!std::isfinite(pixelRadius) || pixelRadius <= 0.0 || !std::isfinite(viewportWidth) ||
        !std::isfinite(viewportHeight) || viewportWidth <= 0.0 || viewportHeight <= 0.0 ||
        !hitPoint.allFinite() || !viewProjection.allFinite())
        return std::nullopt;
    const Eigen::Vector4d clip = viewProjection * hitPoint.homogeneous();
    if (!(clip.w() > 0.0))
        return std::nullopt;
    Eigen::Matrix4d inverse;
    bool invertible = false;
    viewProjection.computeInverseWithCheck(inverse, invertible);
    if (!invertible)
        return std::nullopt;
    // Moving by pixelRadius pixels changes x_ndc by 2·pixelRadius / width; in clip space that
    // is w times as much at the same w, which unprojects at the hit point's depth.
    Eigen::Vector4d moved = clip;
    moved.x() += 2.0 * pixelRadius / viewportWidth * clip.w();
    const Eigen::Vector4d world = inverse * moved;
    if (!(std::abs(world.w()) > 0.0))
        return std::nullopt;
    const double radius = (world.head<3>() / world.w() - hitPoint).norm();
    if (!std::isfinite(radius) || radius <= 0.0)
        return std::nullopt;
    return radius;
}

std::vector<Eigen::Vector3d> spacedDabCentres(const Eigen::Vector3d &lastDab,
                                              const Eigen::Vector3d &cursor, double distance,
                                              int maxDabs)
{
    std::vector<Eigen::Vector3d> centres;
    if (!(distance > 0.0) || !std::isfinite(distance) || !lastDab.allFinite() ||
        !cursor.allFinite())
        return centres;
    const Eigen::Vector3d delta = cursor - lastDab;
    const double length = delta.norm();
    if (!(length >= distance))
        return centres;
    const Eigen::Vector3d direction = delta / length;
    const int count = int(std::min<double>(std::floor(length / distance), maxDabs));
    centres.reserve(count);
    for (int k = 1; k <= count; ++k)
        centres.push_back(lastDab + (distance * k) * direction);
    return centres;
}

} // namespace marionette
