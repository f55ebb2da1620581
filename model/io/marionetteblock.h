#pragma once

#include "model/animation.h"
#include "model/referenceimage.h"

#include "kinematics/doflimits.h"
#include "kinematics/jointtype.h"

#include <Eigen/Core>
#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <vector>

namespace marionette {

/// Marionette's own project data that MS3D has no field for, per joint (in file joint order).
struct MarionetteJointData
{
    QString name; ///< must match the MS3D joint's name, else the entry is ignored
    QString hanimName;
    JointType type = JointType::Ball;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    DofLimits limits;
    Eigen::Vector3d pose = Eigen::Vector3d::Zero();
    /// Full-precision rest transform; used only while it still rounds to the file's floats
    /// (so an edit made by another tool in the MS3D fields wins).
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    Eigen::Vector3d restRotation = Eigen::Vector3d::Zero();
};

/// The whole block: one versioned JSON object between two delimiter lines, appended to the MS3D
/// model comment so MilkShape still opens the file and shows the user's own comment first.
struct MarionetteBlock
{
    /// 1: box limits only. 2: limit modes, locks and swing-twist limits per joint, the pose
    /// library. Version 2 reads version 1 blocks as they are (box limits, no locks, no poses).
    static constexpr int kVersion = 2;

    QString hanimTemplate;
    bool inHanimFrame = false;
    double unitsPerMetre = 1.0;
    std::vector<MarionetteJointData> joints;
    std::vector<ReferenceImage> referenceImages;
    /// The pose library (Animation::namedPoses).
    std::vector<NamedPose> namedPoses;

    /// The block's JSON object (also what glTF files carry in their asset extras).
    QJsonObject toJson() const;
    /// Reads a JSON object written by toJson() into *block (joints and images that are damaged
    /// are left out, each with a warning). False, with a warning, when it has no valid version.
    static bool fromJson(const QJsonObject &root, MarionetteBlock *block, QStringList *warnings);

    /// The delimited block, ready to append to a model comment.
    QByteArray encode() const;

    /// Splits a model comment into the user's text and the block. Returns false when there is
    /// no block (then *userText is the whole comment). A damaged block still returns true with
    /// what could be read, and says what was wrong in *warnings: the MS3D data never depends
    /// on it.
    static bool extract(const QByteArray &comment, QByteArray *userText, MarionetteBlock *block,
                        QStringList *warnings);
    /// Joins the user's text and the block ("\n" between them when the text is not empty).
    static QByteArray join(const QByteArray &userText, const QByteArray &encodedBlock);
};

} // namespace marionette
