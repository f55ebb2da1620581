#include "documentselection.h"

#include "model/document.h"
#include "model/documentedit.h"
#include "model/meshproperties.h"
#include "model/modelling/groupoperations.h"

#include <algorithm>

namespace marionette {

namespace {

template <typename Flag> bool isSelected(Flag flags)
{
    return (flags & DocumentSelection::kSelectedFlag) != 0;
}

/// Applies `op` for `items` to `flags`; true when a flag changed. Hidden items (their own MS3D
/// flag, or `blocked`: in a hidden group) are never selected.
template <typename Flag>
bool combine(std::vector<Flag> &flags, std::span<const int> items, size_t count, SelectionOp op,
             const std::vector<char> &blocked)
{
    bool changed = false;
    auto set = [&](size_t i, bool on) {
        const Flag before = flags[i];
        const bool selectable =
            (before & DocumentSelection::kHiddenFlag) == 0 && (i >= blocked.size() || !blocked[i]);
        flags[i] = on && selectable ? Flag(before | DocumentSelection::kSelectedFlag)
                                    : Flag(before & ~DocumentSelection::kSelectedFlag);
        changed = changed || flags[i] != before;
    };
    if (op == SelectionOp::Replace) {
        std::vector<char> wanted(count, 0);
        for (int i : items) {
            if (i >= 0 && static_cast<size_t>(i) < count)
                wanted[i] = 1;
        }
        for (size_t i = 0; i < count; ++i)
            set(i, wanted[i] != 0);
        return changed;
    }
    for (int i : items) {
        if (i < 0 || static_cast<size_t>(i) >= count)
            continue;
        if (op == SelectionOp::Add)
            set(i, true);
        else if (op == SelectionOp::Remove)
            set(i, false);
        else
            set(i, !isSelected(flags[i]));
    }
    return changed;
}

template <typename Flag> std::vector<Flag> copyFlags(std::span<const Flag> flags, size_t count)
{
    std::vector<Flag> out(flags.begin(), flags.end());
    out.resize(count, 0);
    return out;
}

/// Vertex indices mapped to the source vertex they stand for.
std::vector<int> toSourceVertices(const Mesh &mesh, std::span<const int> vertices)
{
    const int sources = meshprops::sourceVertexCount(mesh);
    const std::span<const int> source = meshprops::sourceVertex(mesh);
    std::vector<int> out;
    out.reserve(vertices.size());
    for (int v : vertices)
        out.push_back(v >= sources && static_cast<size_t>(v) < source.size() ? source[v] : v);
    return out;
}

/// Corner copies carry their source vertex's selection.
void syncDuplicates(const Mesh &mesh, std::vector<std::uint8_t> &flags)
{
    const int sources = meshprops::sourceVertexCount(mesh);
    const std::span<const int> source = meshprops::sourceVertex(mesh);
    for (size_t v = sources; v < flags.size() && v < source.size(); ++v) {
        const int s = source[v];
        if (s < 0 || s >= sources)
            continue;
        flags[v] = std::uint8_t((flags[v] & ~DocumentSelection::kSelectedFlag) |
                                (flags[s] & DocumentSelection::kSelectedFlag));
    }
}

/// Faces in a group the Groups panel hid (MS3D group flag 2): what the views do not draw, so
/// clicks, boxes and Select All do not take them. Empty when no group is hidden.
std::vector<char> facesInHiddenGroups(const DocumentContent &content)
{
    const bool anyHidden = std::any_of(content.groups.begin(), content.groups.end(),
                                       [](const MeshGroup &g) { return g.flags & kGroupHidden; });
    if (!anyHidden)
        return {};
    const std::span<const int> faceGroup = meshprops::faceGroup(content.mesh);
    std::vector<char> blocked(content.mesh.n_faces(), 0);
    for (size_t f = 0; f < blocked.size() && f < faceGroup.size(); ++f) {
        const int g = faceGroup[f];
        blocked[f] = g >= 0 && static_cast<size_t>(g) < content.groups.size() &&
                     (content.groups[g].flags & kGroupHidden);
    }
    return blocked;
}

/// Source vertices whose every face is in a hidden group (loose vertices stay selectable).
std::vector<char> verticesOnlyInHiddenGroups(const DocumentContent &content)
{
    const std::vector<char> hiddenFaces = facesInHiddenGroups(content);
    if (hiddenFaces.empty())
        return {};
    const Mesh &mesh = content.mesh;
    const int sources = meshprops::sourceVertexCount(mesh);
    const std::span<const int> source = meshprops::sourceVertex(mesh);
    std::vector<char> used(sources, 0), visible(sources, 0);
    for (const auto fh : mesh.faces()) {
        for (const auto vh : mesh.fv_range(fh)) {
            int v = vh.idx();
            if (v >= sources && static_cast<size_t>(v) < source.size())
                v = source[v];
            if (v < 0 || v >= sources)
                continue;
            used[v] = 1;
            if (!hiddenFaces[fh.idx()])
                visible[v] = 1;
        }
    }
    std::vector<char> blocked(sources, 0);
    for (int v = 0; v < sources; ++v)
        blocked[v] = used[v] && !visible[v];
    return blocked;
}

std::vector<int> allIndices(size_t count)
{
    std::vector<int> all(count);
    for (size_t i = 0; i < count; ++i)
        all[i] = static_cast<int>(i);
    return all;
}

} // namespace

std::vector<int> DocumentSelection::selectedVertices(const Mesh &mesh)
{
    const std::span<const std::uint8_t> flags = meshprops::vertexFlags(mesh);
    const size_t sources = std::min<size_t>(meshprops::sourceVertexCount(mesh), flags.size());
    std::vector<int> out;
    for (size_t v = 0; v < sources; ++v) {
        if (isSelected(flags[v]))
            out.push_back(static_cast<int>(v));
    }
    return out;
}

std::vector<int> DocumentSelection::selectedFaces(const Mesh &mesh)
{
    const std::span<const std::uint16_t> flags = meshprops::faceFlags(mesh);
    std::vector<int> out;
    for (size_t f = 0; f < flags.size(); ++f) {
        if (isSelected(flags[f]))
            out.push_back(static_cast<int>(f));
    }
    return out;
}

int DocumentSelection::selectedVertexCount(const Mesh &mesh)
{
    const std::span<const std::uint8_t> flags = meshprops::vertexFlags(mesh);
    const size_t sources = std::min<size_t>(meshprops::sourceVertexCount(mesh), flags.size());
    return static_cast<int>(std::count_if(flags.begin(), flags.begin() + sources,
                                          [](std::uint8_t f) { return isSelected(f); }));
}

int DocumentSelection::selectedFaceCount(const Mesh &mesh)
{
    const std::span<const std::uint16_t> flags = meshprops::faceFlags(mesh);
    return static_cast<int>(
        std::count_if(flags.begin(), flags.end(), [](std::uint16_t f) { return isSelected(f); }));
}

bool DocumentSelection::isVertexSelected(const Mesh &mesh, int vertex)
{
    const std::span<const std::uint8_t> flags = meshprops::vertexFlags(mesh);
    return vertex >= 0 && static_cast<size_t>(vertex) < flags.size() && isSelected(flags[vertex]);
}

bool DocumentSelection::isFaceSelected(const Mesh &mesh, int face)
{
    const std::span<const std::uint16_t> flags = meshprops::faceFlags(mesh);
    return face >= 0 && static_cast<size_t>(face) < flags.size() && isSelected(flags[face]);
}

bool DocumentSelection::selectVertices(Document &document, std::span<const int> vertices,
                                       SelectionOp op)
{
    const Mesh &mesh = document.mesh();
    // Computed on a copy: an unchanged selection notifies nobody.
    std::vector<std::uint8_t> flags = copyFlags(meshprops::vertexFlags(mesh), mesh.n_vertices());
    const size_t sources = std::min<size_t>(meshprops::sourceVertexCount(mesh), flags.size());
    if (!combine(flags, toSourceVertices(mesh, vertices), sources, op,
                 verticesOnlyInHiddenGroups(document.content())))
        return false;
    syncDuplicates(mesh, flags);
    write(document, &flags, nullptr);
    return true;
}

bool DocumentSelection::selectFaces(Document &document, std::span<const int> faces, SelectionOp op)
{
    const Mesh &mesh = document.mesh();
    std::vector<std::uint16_t> flags = copyFlags(meshprops::faceFlags(mesh), mesh.n_faces());
    if (!combine(flags, faces, flags.size(), op, facesInHiddenGroups(document.content())))
        return false;
    write(document, nullptr, &flags);
    return true;
}

bool DocumentSelection::selectAllVertices(Document &document)
{
    return selectVertices(document, allIndices(document.mesh().n_vertices()), SelectionOp::Add);
}

bool DocumentSelection::selectAllFaces(Document &document)
{
    return selectFaces(document, allIndices(document.mesh().n_faces()), SelectionOp::Add);
}

bool DocumentSelection::clearVertices(Document &document)
{
    return selectVertices(document, {}, SelectionOp::Replace);
}

bool DocumentSelection::clearFaces(Document &document)
{
    return selectFaces(document, {}, SelectionOp::Replace);
}

bool DocumentSelection::invertVertices(Document &document)
{
    const int sources = meshprops::sourceVertexCount(document.mesh());
    return selectVertices(document, allIndices(sources), SelectionOp::Toggle);
}

bool DocumentSelection::invertFaces(Document &document)
{
    return selectFaces(document, allIndices(document.mesh().n_faces()), SelectionOp::Toggle);
}

void DocumentSelection::write(Document &document, const std::vector<std::uint8_t> *vertexFlags,
                              const std::vector<std::uint16_t> *faceFlags)
{
    DocumentEdit edit(document);
    if (vertexFlags) {
        const std::span<std::uint8_t> target = edit.vertexFlags();
        std::copy_n(vertexFlags->begin(), std::min(target.size(), vertexFlags->size()),
                    target.begin());
    }
    if (faceFlags) {
        const std::span<std::uint16_t> target = edit.faceFlags();
        std::copy_n(faceFlags->begin(), std::min(target.size(), faceFlags->size()), target.begin());
    }
}

} // namespace marionette
