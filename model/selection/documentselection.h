#pragma once

#include "model/mesh.h"

#include <cstdint>
#include <span>
#include <vector>

namespace marionette {

class Document;

/// How a selection gesture combines with what is selected: a click or box replaces, Ctrl adds,
/// Ctrl+Shift removes, and a toggle flips each element.
enum class SelectionOp { Replace, Add, Remove, Toggle };

/// The document's vertex and face selection: the MS3D selected flags, saved with the project as
/// MilkShape saves them. Selecting is not an undo step (MilkShape's behaviour; undo restores
/// edits, not what was picked) and does not mark the document modified; each call here is one
/// transaction with the Selection part. Vertices are source vertices: selecting one selects the
/// corner copies MeshBuilder made of it. Hidden elements (MS3D hidden flag) are never selected.
class DocumentSelection
{
public:
    static constexpr std::uint8_t kSelectedFlag = 1;
    static constexpr std::uint8_t kHiddenFlag = 2;

    static std::vector<int> selectedVertices(const Mesh &mesh);
    static std::vector<int> selectedFaces(const Mesh &mesh);
    static int selectedVertexCount(const Mesh &mesh);
    static int selectedFaceCount(const Mesh &mesh);
    static bool isVertexSelected(const Mesh &mesh, int vertex);
    static bool isFaceSelected(const Mesh &mesh, int face);

    /// Combines `vertices` with the vertex selection. Returns true when it changed.
    static bool selectVertices(Document &document, std::span<const int> vertices, SelectionOp op);
    static bool selectFaces(Document &document, std::span<const int> faces, SelectionOp op);
    static bool selectAllVertices(Document &document);
    static bool selectAllFaces(Document &document);
    static bool clearVertices(Document &document);
    static bool clearFaces(Document &document);
    static bool invertVertices(Document &document);
    static bool invertFaces(Document &document);

private:
    /// Writes new vertex flags (when not null) and face flags in one transaction.
    static void write(Document &document, const std::vector<std::uint8_t> *vertexFlags,
                      const std::vector<std::uint16_t> *faceFlags);
};

} // namespace marionette
