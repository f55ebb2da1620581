#include "gltfaccessors.h"

#include <QCoreApplication>

#include <cmath>
#include <cstring>

namespace marionette {
namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(GltfFormat)
};

int componentCount(int type)
{
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return 1;
    case TINYGLTF_TYPE_VEC2:
        return 2;
    case TINYGLTF_TYPE_VEC3:
        return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2:
        return 4;
    case TINYGLTF_TYPE_MAT3:
        return 9;
    case TINYGLTF_TYPE_MAT4:
        return 16;
    default:
        return 0;
    }
}

int componentSize(int componentType)
{
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0;
    }
}

/// Where an accessor's elements are: a pointer to the first and the stride, after every check.
/// `data` is null for an accessor without a buffer view (all zeros, as glTF defines it).
struct Located
{
    const unsigned char *data = nullptr;
    std::size_t stride = 0;
    std::size_t count = 0;
    int componentType = 0;
    int components = 0;
    bool normalized = false;
};

bool locate(const tinygltf::Model &model, int index, int components, Located *out, QString *problem)
{
    if (index < 0 || std::size_t(index) >= model.accessors.size()) {
        *problem = Text::tr("accessor %1 does not exist").arg(index);
        return false;
    }
    const tinygltf::Accessor &a = model.accessors[std::size_t(index)];
    auto fail = [&](const QString &why) {
        *problem = Text::tr("accessor %1: %2").arg(index).arg(why);
        return false;
    };
    const int size = componentSize(a.componentType);
    if (size == 0)
        return fail(Text::tr("unknown component type %1").arg(a.componentType));
    if (componentCount(a.type) != components)
        return fail(Text::tr("has %1 components per element where %2 are needed")
                        .arg(componentCount(a.type))
                        .arg(components));
    if (a.sparse.isSparse)
        return fail(Text::tr("sparse accessors are not supported"));
    if (a.count > kMaxGltfAccessorCount)
        return fail(Text::tr("%1 elements is more than this reader accepts (%2)")
                        .arg(a.count)
                        .arg(kMaxGltfAccessorCount));
    out->count = a.count;
    out->componentType = a.componentType;
    out->components = components;
    out->normalized = a.normalized;
    const std::size_t elementSize = std::size_t(size) * std::size_t(components);
    if (a.bufferView < 0)
        return true;
    if (std::size_t(a.bufferView) >= model.bufferViews.size())
        return fail(Text::tr("buffer view %1 does not exist").arg(a.bufferView));
    const tinygltf::BufferView &view = model.bufferViews[std::size_t(a.bufferView)];
    if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
        return fail(Text::tr("buffer %1 does not exist").arg(view.buffer));
    const std::vector<unsigned char> &buffer = model.buffers[std::size_t(view.buffer)].data;
    const std::size_t stride = view.byteStride == 0 ? elementSize : view.byteStride;
    if (stride < elementSize || stride > 252)
        return fail(Text::tr("byte stride %1 does not fit elements of %2 bytes")
                        .arg(stride)
                        .arg(elementSize));
    // Everything in 64 bits and compared before adding: no overflow whatever the file says.
    const std::uint64_t viewEnd = std::uint64_t(view.byteOffset) + view.byteLength;
    if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() ||
        viewEnd > buffer.size())
        return fail(
            Text::tr("its buffer view lies outside its buffer (%1 bytes)").arg(buffer.size()));
    if (a.count == 0)
        return true;
    const std::uint64_t needed =
        std::uint64_t(a.byteOffset) + std::uint64_t(stride) * (a.count - 1) + elementSize;
    if (a.byteOffset > view.byteLength || needed > view.byteLength)
        return fail(Text::tr("%1 elements do not fit in its buffer view (%2 bytes)")
                        .arg(a.count)
                        .arg(view.byteLength));
    out->data = buffer.data() + view.byteOffset + a.byteOffset;
    out->stride = stride;
    return true;
}

template <typename T> T load(const unsigned char *p)
{
    T value;
    std::memcpy(&value, p, sizeof(T));
    return value;
}

double component(const Located &l, const unsigned char *p, bool normalise)
{
    switch (l.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalise ? load<std::uint8_t>(p) / 255.0 : load<std::uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return normalise ? load<std::uint16_t>(p) / 65535.0 : load<std::uint16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return load<std::uint32_t>(p);
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return normalise ? std::max(load<std::int8_t>(p) / 127.0, -1.0) : load<std::int8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        return normalise ? std::max(load<std::int16_t>(p) / 32767.0, -1.0) : load<std::int16_t>(p);
    default:
        return 0.0;
    }
}

} // namespace

bool readGltfFloats(const tinygltf::Model &model, int index, int components,
                    std::vector<float> *out, QString *problem)
{
    Located l;
    if (!locate(model, index, components, &l, problem))
        return false;
    if (l.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !l.normalized) {
        *problem = Text::tr("accessor %1: integer components where floats or normalised integers "
                            "are needed")
                       .arg(index);
        return false;
    }
    out->assign(l.count * std::size_t(components), 0.0f);
    if (!l.data)
        return true;
    const int size = componentSize(l.componentType);
    for (std::size_t e = 0; e < l.count; ++e) {
        const unsigned char *p = l.data + e * l.stride;
        for (int c = 0; c < components; ++c) {
            const float v = static_cast<float>(component(l, p + c * size, true));
            if (!std::isfinite(v)) {
                *problem =
                    Text::tr("accessor %1: element %2 is not a finite number").arg(index).arg(e);
                return false;
            }
            (*out)[e * std::size_t(components) + std::size_t(c)] = v;
        }
    }
    return true;
}

bool readGltfUints(const tinygltf::Model &model, int index, int components,
                   std::vector<std::uint32_t> *out, QString *problem)
{
    Located l;
    if (!locate(model, index, components, &l, problem))
        return false;
    if (l.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        l.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        l.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
        *problem = Text::tr("accessor %1: unsigned integers are needed").arg(index);
        return false;
    }
    out->assign(l.count * std::size_t(components), 0u);
    if (!l.data)
        return true;
    const int size = componentSize(l.componentType);
    for (std::size_t e = 0; e < l.count; ++e) {
        const unsigned char *p = l.data + e * l.stride;
        for (int c = 0; c < components; ++c)
            (*out)[e * std::size_t(components) + std::size_t(c)] =
                static_cast<std::uint32_t>(component(l, p + c * size, false));
    }
    return true;
}

bool gltfViewBytes(const tinygltf::Model &model, int index, std::size_t elementSize,
                   const unsigned char **data, std::size_t *size, QString *problem)
{
    if (index < 0 || std::size_t(index) >= model.bufferViews.size()) {
        *problem = Text::tr("buffer view %1 does not exist").arg(index);
        return false;
    }
    const tinygltf::BufferView &view = model.bufferViews[std::size_t(index)];
    if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size()) {
        *problem = Text::tr("buffer view %1: buffer %2 does not exist").arg(index).arg(view.buffer);
        return false;
    }
    const std::vector<unsigned char> &buffer = model.buffers[std::size_t(view.buffer)].data;
    if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset ||
        (elementSize > 0 && view.byteLength % elementSize != 0)) {
        *problem = Text::tr("buffer view %1 does not fit its buffer").arg(index);
        return false;
    }
    *data = buffer.data() + view.byteOffset;
    *size = view.byteLength;
    return true;
}

} // namespace marionette
