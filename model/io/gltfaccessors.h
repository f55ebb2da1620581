#pragma once

#include "tinygltf.h"

#include <QString>

#include <cstdint>
#include <vector>

namespace marionette {

/// Most elements one accessor may have (2^26: far beyond any real model, small enough that
/// the arrays read from it always fit in memory).
inline constexpr std::size_t kMaxGltfAccessorCount = std::size_t(1) << 26;

/// Reads accessor `index` of `model` as floats, `components` per element (the accessor's type
/// must have that many: 1, 2, 3, 4 or 16). FLOAT components are taken as they are, normalised
/// integer components are scaled to [0, 1] or [-1, 1] (as glTF defines them). Every byte read is
/// checked to be inside its buffer view and buffer, every value to be finite; sparse accessors
/// are refused. False with the reason (naming the accessor) otherwise.
bool readGltfFloats(const tinygltf::Model &model, int index, int components,
                    std::vector<float> *out, QString *problem);
/// The same for unsigned integer accessors (UNSIGNED_BYTE, _SHORT or _INT components).
bool readGltfUints(const tinygltf::Model &model, int index, int components,
                   std::vector<std::uint32_t> *out, QString *problem);
/// The bytes of buffer view `index`, after checking that it lies inside its buffer and holds a
/// whole number of `elementSize`-byte elements.
bool gltfViewBytes(const tinygltf::Model &model, int index, std::size_t elementSize,
                   const unsigned char **data, std::size_t *size, QString *problem);

} // namespace marionette
