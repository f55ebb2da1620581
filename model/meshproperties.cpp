#include "meshproperties.h"

#include <OpenMesh/Core/Utils/PropertyManager.hh>

namespace marionette::meshprops {
namespace {

template <typename Handle, typename T> std::span<T> mutableProperty(Mesh &mesh, const char *name)
{
    auto manager = OpenMesh::getOrMakeProperty<Handle, T>(mesh, name);
    auto &vector = mesh.property(manager.getRawProperty()).data_vector();
    return {vector.data(), vector.size()};
}

template <typename PropHandle, typename T>
std::span<const T> constProperty(const Mesh &mesh, const char *name)
{
    PropHandle handle;
    if (!mesh.get_property_handle(handle, name))
        return {};
    const auto &vector = mesh.property(handle).data_vector();
    return {vector.data(), vector.size()};
}

} // namespace

std::span<StoredMs3dWeights> storedMs3dWeights(Mesh &mesh)
{
    return mutableProperty<OpenMesh::VertexHandle, StoredMs3dWeights>(mesh, kStoredMs3dWeights);
}
std::span<const StoredMs3dWeights> storedMs3dWeights(const Mesh &mesh)
{
    return constProperty<OpenMesh::VPropHandleT<StoredMs3dWeights>, StoredMs3dWeights>(
        mesh, kStoredMs3dWeights);
}

std::span<SkinInfluences> weights(Mesh &mesh)
{
    return mutableProperty<OpenMesh::VertexHandle, SkinInfluences>(mesh, kWeights);
}
std::span<const SkinInfluences> weights(const Mesh &mesh)
{
    return constProperty<OpenMesh::VPropHandleT<SkinInfluences>, SkinInfluences>(mesh, kWeights);
}

std::span<int> sourceVertex(Mesh &mesh)
{
    return mutableProperty<OpenMesh::VertexHandle, int>(mesh, kSourceVertex);
}
std::span<const int> sourceVertex(const Mesh &mesh)
{
    return constProperty<OpenMesh::VPropHandleT<int>, int>(mesh, kSourceVertex);
}

int sourceVertexCount(const Mesh &mesh)
{
    OpenMesh::MPropHandleT<int> handle;
    if (!mesh.get_property_handle(handle, kSourceVertexCount))
        return static_cast<int>(mesh.n_vertices());
    return mesh.property(handle);
}

void setSourceVertexCount(Mesh &mesh, int count)
{
    auto manager = OpenMesh::getOrMakeProperty<void, int>(mesh, kSourceVertexCount);
    *manager = count;
}

std::span<std::uint8_t> vertexFlags(Mesh &mesh)
{
    return mutableProperty<OpenMesh::VertexHandle, std::uint8_t>(mesh, kVertexFlags);
}
std::span<const std::uint8_t> vertexFlags(const Mesh &mesh)
{
    return constProperty<OpenMesh::VPropHandleT<std::uint8_t>, std::uint8_t>(mesh, kVertexFlags);
}
std::span<int> faceGroup(Mesh &mesh)
{
    return mutableProperty<OpenMesh::FaceHandle, int>(mesh, kFaceGroup);
}
std::span<const int> faceGroup(const Mesh &mesh)
{
    return constProperty<OpenMesh::FPropHandleT<int>, int>(mesh, kFaceGroup);
}
std::span<std::uint16_t> faceFlags(Mesh &mesh)
{
    return mutableProperty<OpenMesh::FaceHandle, std::uint16_t>(mesh, kFaceFlags);
}
std::span<const std::uint16_t> faceFlags(const Mesh &mesh)
{
    return constProperty<OpenMesh::FPropHandleT<std::uint16_t>, std::uint16_t>(mesh, kFaceFlags);
}
std::span<std::uint8_t> smoothingGroup(Mesh &mesh)
{
    return mutableProperty<OpenMesh::FaceHandle, std::uint8_t>(mesh, kSmoothingGroup);
}
std::span<const std::uint8_t> smoothingGroup(const Mesh &mesh)
{
    return constProperty<OpenMesh::FPropHandleT<std::uint8_t>, std::uint8_t>(mesh, kSmoothingGroup);
}

} // namespace marionette::meshprops
