#pragma once

#include "model/jointid.h"
#include "model/skininfluences.h"

#include <QString>
#include <QStringList>

#include <utility>
#include <vector>

namespace marionette {

struct DocumentContent;

/// One thing a document holds that an MS3D file cannot (what contentToMs3d() would refuse).
struct Ms3dFitProblem
{
    enum class Kind {
        GroupName,      ///< not storable (over 31 Latin-1 characters)
        MaterialName,   ///< not storable
        JointName,      ///< not storable, empty, or the same as another joint's
        TexturePath,    ///< a texture or alpha map path over 127 Latin-1 characters
        Weights,        ///< not whole percents
        Vertices,       ///< more than 65,534 vertices
        Triangles,      ///< more than 65,534 triangles
        GroupTriangles, ///< a group with more than 65,535 triangles
        Groups,         ///< more than 255 groups
        Materials,      ///< more than 128 materials
        Joints,         ///< more than 128 joints
        Keys,           ///< more than 65,535 keys in one channel of a joint
    };
    Kind kind;
    /// The group, material or vertex index, or the joint's rig index; -1 for counts.
    int index = -1;
    /// Translated, one line, naming what does not fit and the limit.
    QString description;
    /// True when planMs3dFit() changes the document so that it fits (names, paths, weights);
    /// false when only another format can hold it (counts).
    bool fixable = false;
};

/// Everything in `content` that MS3D cannot hold, in the order a Save dialog lists it. Empty
/// when an MS3D save will succeed.
std::vector<Ms3dFitProblem> ms3dFitProblems(const DocumentContent &content);

/// The changes that make a document fit MS3D without losing what it means: names made storable
/// and joint names unique (Ms3dNames: é stays, Cyrillic is transliterated, the rest replaced;
/// "B", "B.001"), texture paths too long for MS3D cut to their file name, weights quantised to
/// whole percents. Counts beyond the format cannot be fixed this way: ms3dFitProblems() still
/// lists them after applyMs3dFit(). Each change is separate so that an editor can make them
/// undoable commands (rename joint, set weights, ...).
struct Ms3dFit
{
    std::vector<std::pair<int, QString>> groupNames;    ///< group index → new name
    std::vector<std::pair<int, QString>> materialNames; ///< material index → new name
    std::vector<std::pair<JointId, QString>> jointNames;
    /// material index → new texture path / alpha map path
    std::vector<std::pair<int, QString>> texturePaths;
    std::vector<std::pair<int, QString>> alphaMapPaths;
    std::vector<int> weightVertices;     ///< vertices whose weights change…
    std::vector<SkinInfluences> weights; ///< …to these (same order)
    /// One translated line per change ("Group “…” renamed “…”", "12 vertices: weights rounded
    /// to whole percents"), for the report shown to the user.
    QStringList report;

    bool isEmpty() const { return report.isEmpty(); }
};

/// What to change in `content` so that it fits MS3D (see Ms3dFit).
Ms3dFit planMs3dFit(const DocumentContent &content);

/// Applies `fit` (from planMs3dFit() on the same content) to `*content`.
void applyMs3dFit(const Ms3dFit &fit, DocumentContent *content);

} // namespace marionette
