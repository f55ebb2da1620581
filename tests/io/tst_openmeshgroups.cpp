// Groups and materials on import (issue 9 §3) and the import report (issue 10 §2 and §6): OBJ
// "g"/"o" groups and "usemtl" materials become MS3D groups and materials, coloured from the
// .mtl beside the file; names are made MS3D-safe as they are read; normal steps are notes,
// lost or changed data are warnings; whatever was imported can be saved as MS3D.

#include "openmeshtestutil.h"

#include "model/io/ms3dformat.h"

#include <QDir>
#include <QTemporaryDir>
#include <QTest>

using namespace marionette;
using namespace openmeshtest;

namespace {

// A character: body (two quads) and eyes (one triangle each), two groups and two materials.
const QByteArray kCharacter = "# two groups, two materials\n"
                              "mtllib character.mtl\n"
                              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 2 0\nv 1 2 0\n"
                              "v 0.2 1.5 0.1\nv 0.3 1.5 0.1\nv 0.25 1.6 0.1\n"
                              "v 0.7 1.5 0.1\nv 0.8 1.5 0.1\nv 0.75 1.6 0.1\n"
                              "g body\nusemtl skin\nf 1 2 3 4\nf 4 3 6 5\n"
                              "o eyes\nusemtl iris\nf 7 8 9\nf 10 11 12\n";
const QByteArray kMaterials = "newmtl skin\nKa 0.1 0.1 0.1\nKd 0.9 0.7 0.6\nKs 0.2 0.2 0.2\n"
                              "Ns 250\nmap_Kd textures/skin.png\n"
                              "newmtl iris\nKd 0.1 0.3 0.8\nd 0.5\nmap_Kd -s 1 1 1 iris.png\n";

int trianglesOf(const DocumentContent &c, int group)
{
    int n = 0;
    for (int g : meshprops::faceGroup(c.mesh))
        n += g == group ? 1 : 0;
    return n;
}

} // namespace

class TestOpenMeshGroups : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString path(const QString &name) const { return m_dir.filePath(name); }

    bool read(const QString &file, DocumentContent *content, QStringList *warnings,
              QStringList *notes)
    {
        ReadOptions options;
        options.notes = notes;
        IoError error;
        const bool ok = FormatRegistry::readFile(file, content, &error, warnings, options);
        if (!ok)
            qWarning("%s", qPrintable(error.message()));
        return ok;
    }

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void objGroupsAndMaterials()
    {
        writeBytes(path("character.obj"), kCharacter);
        writeBytes(path("character.mtl"), kMaterials);
        DocumentContent c;
        QStringList warnings, notes;
        QVERIFY(read(path("character.obj"), &c, &warnings, &notes));
        QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join('|')));
        QCOMPARE(int(c.groups.size()), 2);
        QCOMPARE(c.groups[0].name, QStringLiteral("body"));
        QCOMPARE(c.groups[1].name, QStringLiteral("eyes"));
        QCOMPARE(int(c.materials.size()), 2);
        QCOMPARE(c.materials[0].name, QStringLiteral("skin"));
        QCOMPARE(c.materials[1].name, QStringLiteral("iris"));
        QCOMPARE(c.groups[0].materialIndex, 0);
        QCOMPARE(c.groups[1].materialIndex, 1);
        // Two quads = four triangles of body; two eye triangles.
        QCOMPARE(trianglesOf(c, 0), 4);
        QCOMPARE(trianglesOf(c, 1), 2);
        QCOMPARE(c.groups[0].triangleOrder, (std::vector<int>{0, 1, 2, 3}));
        QCOMPARE(c.groups[1].triangleOrder, (std::vector<int>{4, 5}));
        // Colours, shininess, opacity and textures from the .mtl.
        const Material &skin = c.materials[0];
        QCOMPARE(skin.diffuse[0], 0.9f);
        QCOMPARE(skin.diffuse[2], 0.6f);
        QCOMPARE(skin.ambient[1], 0.1f);
        QCOMPARE(skin.specular[0], 0.2f);
        QCOMPARE(skin.shininess, 32.0f); // Ns 250 of 1000 → 32 of 128
        QCOMPARE(skin.texture, QStringLiteral("textures/skin.png"));
        const Material &iris = c.materials[1];
        QCOMPARE(iris.transparency, 0.5f);
        QCOMPARE(iris.texture, QStringLiteral("iris.png"));
        // Splitting the quads is a normal step: a note, not a warning.
        QVERIFY2(notes.join(' ').contains(QStringLiteral("split")), qPrintable(notes.join('|')));

        // The groups and materials survive an MS3D save.
        IoError error;
        QVERIFY(Ms3dFormat().write(path("character.ms3d"), c, {}, &error, nullptr));
        DocumentContent back;
        QVERIFY(read(path("character.ms3d"), &back, nullptr, nullptr));
        QCOMPARE(back.groups[1].name, QStringLiteral("eyes"));
        QCOMPARE(back.materials[1].diffuse, c.materials[1].diffuse);
        QCOMPARE(trianglesOf(back, 1), 2);
    }

    void omKeepsTheGroups()
    {
        // OM files Marionette writes keep the face groups and their material names.
        writeBytes(path("character.obj"), kCharacter);
        writeBytes(path("character.mtl"), kMaterials);
        DocumentContent c;
        QVERIFY(read(path("character.obj"), &c, nullptr, nullptr));
        IoError error;
        QStringList warnings;
        QVERIFY2(FormatRegistry::writeFile(path("character.om"), c, {}, &error, &warnings),
                 qPrintable(error.message()));
        DocumentContent back;
        QVERIFY(read(path("character.om"), &back, nullptr, nullptr));
        QCOMPARE(int(back.groups.size()), 2);
        QCOMPARE(back.groups[0].name, QStringLiteral("body"));
        QCOMPARE(back.groups[1].name, QStringLiteral("eyes"));
        QCOMPARE(back.materials[back.groups[1].materialIndex].name, QStringLiteral("iris"));
        QCOMPARE(trianglesOf(back, 0), 4);
        QCOMPARE(trianglesOf(back, 1), 2);
    }

    void missingMaterialLibraryIsANote()
    {
        writeBytes(path("nomtl.obj"), QByteArray(kCharacter).replace("character.mtl", "gone.mtl"));
        DocumentContent c;
        QStringList warnings, notes;
        QVERIFY(read(path("nomtl.obj"), &c, &warnings, &notes));
        QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join('|')));
        QVERIFY2(notes.join(' ').contains(QStringLiteral("gone.mtl")), qPrintable(notes.join('|')));
        QCOMPARE(int(c.materials.size()), 2);
        QCOMPARE(c.materials[1].name, QStringLiteral("iris"));
        QCOMPARE(c.materials[1].diffuse, Material().diffuse);
    }

    void groupWithTwoMaterialsBecomesTwoGroups()
    {
        writeBytes(path("two.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                    "g body\nusemtl skin\nf 1 2 3\nusemtl cloth\nf 2 4 3\n"
                                    "usemtl skin\nf 1 3 2\n");
        DocumentContent c;
        QStringList warnings;
        QVERIFY(read(path("two.obj"), &c, &warnings, nullptr));
        QCOMPARE(int(c.groups.size()), 2);
        QCOMPARE(c.groups[0].name, QStringLiteral("body_skin"));
        QCOMPARE(c.groups[1].name, QStringLiteral("body_cloth"));
        QCOMPARE(trianglesOf(c, 0), 2);
        QCOMPARE(c.groups[1].materialIndex, 1);
    }

    void faceGroupsWithoutNamesKeepTheFileName()
    {
        // Faces before any "g" belong to a group named after the file.
        writeBytes(path("plain.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\n"
                                      "g lid\nf 2 4 3\n");
        DocumentContent c;
        QVERIFY(read(path("plain.obj"), &c, nullptr, nullptr));
        QCOMPARE(int(c.groups.size()), 2);
        QCOMPARE(c.groups[0].name, QStringLiteral("plain"));
        QCOMPARE(c.groups[1].name, QStringLiteral("lid"));
        QCOMPARE(c.materials[0].name, QStringLiteral("default"));
    }

    void namesAreMadeMs3dSafeOnImport_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("group");
        // Issue 10 §2: 32 characters, and Cyrillic, could never be saved.
        QTest::newRow("32 characters") << "a_character_base_mesh_version_02.obj"
                                       << "a_character_base_mesh_version_0";
        QTest::newRow("cyrillic") << "модель.obj"
                                  << "model";
        QTest::newRow("latin-1 stays") << "café.obj"
                                       << "café";
        QTest::newRow("other scripts replaced") << "人形.obj"
                                                << "__";
    }

    void namesAreMadeMs3dSafeOnImport()
    {
        QFETCH(QString, file);
        QFETCH(QString, group);
        writeBytes(path(file), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        DocumentContent c;
        QStringList warnings, notes;
        QVERIFY(read(path(file), &c, &warnings, &notes));
        QCOMPARE(c.groups[0].name, group);
        if (group != QFileInfo(file).completeBaseName())
            QVERIFY2(notes.join(' ').contains(group), qPrintable(notes.join('|')));
        else
            QVERIFY2(notes.isEmpty(), qPrintable(notes.join('|')));
        IoError error;
        QVERIFY2(Ms3dFormat().write(path(file + ".ms3d"), c, {}, &error, nullptr),
                 qPrintable(error.message()));
    }

    void cyrillicMaterialNamesAreTransliterated()
    {
        writeBytes(path("mat.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl кожа\nf 1 2 3\n");
        DocumentContent c;
        QVERIFY(read(path("mat.obj"), &c, nullptr, nullptr));
        QCOMPARE(c.materials[0].name, QStringLiteral("kozha"));
    }
};

QTEST_GUILESS_MAIN(TestOpenMeshGroups)
#include "tst_openmeshgroups.moc"
