#pragma once

// Test helper shared by the tst_ms3d* suites: the real sample files and what
// ../shared/testdata/ms3d/SOURCES.md says about each (counts found by an independent
// reference parser, Irrlicht and Assimp; see that file). Never copy the files themselves.

#include <QDir>
#include <QFile>
#include <QString>
#include <QStringList>

namespace ms3dtest {

/// What SOURCES.md states about one sample. -1 / empty = not stated there.
struct SampleFacts
{
    const char *file;
    int vertices, triangles, groups, materials, joints;
    int rotationKeys, translationKeys;
    float fps;
    int totalFrames;
    int groupComments, materialComments, jointComments; ///< -1: no comments block
    int modelCommentLength;                             ///< -1: no model comment
    int vertexExtraSubVersion;                          ///< 0: no vertex extra block
    bool jointExtra, modelExtra;
    float jointSize;
    int transparencyMode;
    float alphaRef;
    const char *influences; ///< "count:vertices ..." histogram, "" = not stated
    bool debianModel;       ///< from assimp-testmodels, not ../shared
};

// NaN-free "not stated" marker for floats.
constexpr float kUnstated = -12345.0f;

// clang-format off
inline const SampleFacts kSamples[] = {
    // file                              V     T     G   M   J   rot.keys trans.keys fps frames  comments g/m/j  model  vx  jx    mx    jointSize mode alphaRef  influences
    {"glscene_Woman4.ms3d",              1789, 3450, 10, 2,  31, 66123, 3123, 15, 2133,  10, 1, 0,  66, 3, true,  true,  0.01f, 2,  0.0f, "1:1125 2:630 3:34", false},
    {"psionic_ninja_commented.ms3d",     839,  1007, 2,  2,  28, 1880,  1880, 25, 300,   1,  1, 1,  18, 2, true,  true,  1.0f,  0,  0.5f, "1:839", false},
    {"psionic_dwarf_h3dview.ms3d",       1249, 1664, 3,  1,  44, 6899,  6899, 30, 300,   0,  0, 0, 689, 2, true,  true,  1.0f,  0,  0.5f, "1:1249", false},
    {"psionic_dwarf2.ms3d",              859,  1664, 3,  3,  46, 7114,  7114, 30, 550,   0,  0, 0,  -1, 3, true,  true,  0.0f,  0,  0.5f, "1:859", false},
    {"psionic_beast.ms3d",               2037, 3804, 9,  1,  54, 5479,  5479, 30, 400,   0,  0, 0,  -1, 1, false, false, kUnstated, -1, kUnstated, "1:2037", false},
    {"psionic_zombie02.ms3d",            377,  735,  1,  1,  19, 853,   853,  24, 200,  -1, -1, -1, -1, 0, false, false, kUnstated, -1, kUnstated, "", false},
    {"angle3d_animated_cylinder.ms3d",   86,   168,  1,  0,  3,  15,    15,   24, 300,   0,  0, 0,  -1, 2, false, false, kUnstated, -1, kUnstated, "1:50 2:36", false},
    {"h3dview_Bird.ms3d",                142,  250,  1,  1,  12, 42,    41,   1,  32,    0,  0, 0,  -1, 2, true,  true,  0.0f,  0,  0.0f, "1:37 2:51 3:22 4:32", false},
    {"javatest_mech10.ms3d",             2620, 1892, 10, 10, 10, 50,    50,   24, 32,    0,  0, 0,  -1, 2, true,  true,  0.0f,  0,  0.5f, "0:172 1:2448", false},
    {"h3dview_bonesgroup.ms3d",          122,  168,  2,  1,  5,  9,     9,    1,  -1,   -2, -2, -2, -2, 3, true,  true,  kUnstated, -1, kUnstated, "0:49 1:73", false},
    // Debian assimp-testmodels (SOURCES.md, last table): counts and blocks only.
    {"Wuson.ms3d",                       2117, 3732, 1,  0,  0,  0,     0,    -1, -1,   -2, -2, -2, -2, 3, true,  true,  kUnstated, -1, kUnstated, "", true},
    {"jeep1.ms3d",                       1190, 2032, 7,  1,  0,  0,     0,    -1, -1,   -1, -1, -1, -1, 0, false, false, kUnstated, -1, kUnstated, "", true},
    {"twospheres.ms3d",                  124,  240,  2,  0,  0,  0,     0,    -1, -1,   -2, -2, -2, -2, 3, true,  true,  kUnstated, -1, kUnstated, "", true},
    {"twospheres_withmats.ms3d",         124,  240,  2,  2,  0,  0,     0,    -1, -1,   -2, -2, -2, -2, 3, true,  true,  kUnstated, -1, kUnstated, "", true},
};
// clang-format on
// For comment counts, -2 means "a comments block exists, counts not stated".

inline QString sharedSampleDir()
{
    return QStringLiteral(MARIONETTE_SHARED_DIR "/testdata/ms3d/");
}

inline QString debianSampleDir()
{
    return QStringLiteral("/usr/share/assimp/models/MS3D/");
}

inline QString samplePath(const SampleFacts &facts)
{
    return (facts.debianModel ? debianSampleDir() : sharedSampleDir()) +
           QString::fromLatin1(facts.file);
}

/// Paths of every sample present on this machine (shared folder and Debian's test models).
inline QStringList presentSamplePaths()
{
    QStringList paths;
    for (const SampleFacts &facts : kSamples)
        if (QFile::exists(samplePath(facts)))
            paths.append(samplePath(facts));
    return paths;
}

inline QByteArray readAllBytes(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return QByteArray();
    return f.readAll();
}

} // namespace ms3dtest
