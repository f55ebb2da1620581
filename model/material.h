#pragma once

#include <QString>

#include <array>
#include <cstdint>

namespace marionette {

/// A surface material as MS3D describes it (colours RGBA 0..1). `transparency` is opacity,
/// 1 = opaque, as MilkShape uses it. Texture paths are kept exactly as the file wrote them.
struct Material
{
    QString name;
    std::array<float, 4> ambient{0.2f, 0.2f, 0.2f, 1.0f};
    std::array<float, 4> diffuse{0.8f, 0.8f, 0.8f, 1.0f};
    std::array<float, 4> specular{0.0f, 0.0f, 0.0f, 1.0f};
    std::array<float, 4> emissive{0.0f, 0.0f, 0.0f, 1.0f};
    float shininess = 0.0f;
    float transparency = 1.0f;
    std::uint8_t mode = 0;
    QString texture;
    QString alphaMap;
    QString comment;

    friend bool operator==(const Material &, const Material &) = default;
};

} // namespace marionette
