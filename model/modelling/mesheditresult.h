#pragma once

#include "geometrypatch.h"

#include "model/material.h"
#include "model/mesh.h"
#include "model/meshgroup.h"

#include <QString>

#include <memory>
#include <vector>

namespace marionette {

struct DocumentContent;

/// The mesh part of a document (what Document::swapMesh() exchanges): triangles with their
/// per-element properties, the groups and the materials.
struct MeshPart
{
    Mesh mesh;
    std::vector<MeshGroup> groups;
    std::vector<Material> materials;
};

/// What a modelling operation (model/modelling/) returns: either a refusal with its reason, or
/// the edit, as a whole new mesh part (topology, groups, materials, corner data) or, for edits
/// that only move vertices, a GeometryPatch. Pass it to EditMeshCommand to make it one undo
/// step. Move-only (an OpenMesh mesh can only be copied, so the part travels by pointer).
struct MeshEditResult
{
    /// Translated reason for a refusal (what is wrong and how to fix it); empty on success.
    QString error;
    /// Translated undo text ("Extrude 4 faces").
    QString text;
    /// Translated remark for the status bar on success, e.g. what was dropped; often empty.
    QString note;
    /// The new mesh part, for edits that change more than positions and normals.
    std::unique_ptr<MeshPart> part;
    /// Positions and normals only, for transforms (smaller undo steps).
    std::unique_ptr<GeometryPatch> geometry;
    /// What the editor should select afterwards, as indices into the result: the moved,
    /// created or remaining vertices and faces of the operation.
    std::vector<int> vertices;
    std::vector<int> faces;
    /// The group or material the operation made or edited, -1 when none.
    int group = -1;
    int material = -1;

    bool ok() const { return error.isEmpty(); }
    /// True when there is something to apply (false for a refusal or an edit that changes
    /// nothing, such as a move by zero).
    bool changes() const { return ok() && (part || (geometry && !geometry->isEmpty())); }

    static MeshEditResult refused(const QString &reason);
    /// A result holding a copy of the content's mesh part, for edits of groups, materials or
    /// corner data that leave the topology as it is.
    static MeshEditResult copyOf(const DocumentContent &content, const QString &text);
};

} // namespace marionette
