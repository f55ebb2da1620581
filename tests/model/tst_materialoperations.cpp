// Materials and textures (issue 9 §4, model side): create, rename, delete, set colours and
// maps with paths relative to the project; texture lookup the way users expect, on the real
// MilkShape samples and their images (../shared/testdata/ms3d/textures, see SOURCES.md there);
// missing, folder and broken textures reported once with the file named.
#include "modellingtestsupport.h"

#include "model/modelling/materialoperations.h"
#include "model/modelling/texturecache.h"
#include "model/modelling/texturelookup.h"

#include <QFile>
#include <QImage>

using namespace marionette;
using namespace marionette::testing;

namespace {

bool writeFile(const QString &path, const QByteArray &bytes)
{
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size();
}

bool writePng(const QString &path)
{
    QDir().mkpath(QFileInfo(path).absolutePath());
    QImage image(4, 4, QImage::Format_ARGB32);
    image.fill(qRgba(10, 20, 30, 128));
    return image.save(path, "PNG");
}

} // namespace

class TestMaterialOperations : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void createRenameDelete()
    {
        auto doc = documentWith(modelContent());
        QCOMPARE(doc->content().materials.size(), size_t(2));
        MeshEditResult added = addMaterial(doc->content());
        QCOMPARE(added.material, 2);
        checkEdit(*doc, std::move(added));
        QCOMPARE(doc->content().materials[2].name, QStringLiteral("Material01"));
        QCOMPARE(doc->content().materials[2], [] {
            Material m;
            m.name = QStringLiteral("Material01");
            return m;
        }());
        checkEdit(*doc, renameMaterial(doc->content(), 2, QStringLiteral("hair")));
        QCOMPARE(doc->content().materials[2].name, QStringLiteral("hair"));
        checkRefused(*doc, renameMaterial(doc->content(), 2, QString(32, QLatin1Char('h'))),
                     "at most 31");
        checkRefused(*doc, renameMaterial(doc->content(), 2, QStringLiteral("ħair")), "Latin-1");
        checkRefused(*doc, renameMaterial(doc->content(), 9, QStringLiteral("x")), "exist");

        // Deleting material 0: the group that used it has none, the one using 1 now uses 0.
        QCOMPARE(doc->content().groups[0].materialIndex, 0);
        QCOMPARE(doc->content().groups[1].materialIndex, 1);
        checkEdit(*doc, deleteMaterial(doc->content(), 0));
        QCOMPARE(doc->content().materials.size(), size_t(2));
        QCOMPARE(doc->content().materials[0].name, QStringLiteral("cloth"));
        QCOMPARE(doc->content().groups[0].materialIndex, -1);
        QCOMPARE(doc->content().groups[1].materialIndex, 0);
        checkRefused(*doc, deleteMaterial(doc->content(), 5), "exist");
    }

    void coloursAndValuesAreChecked()
    {
        auto doc = documentWith(modelContent());
        Material m = doc->content().materials[1];
        m.diffuse = {1.0f, 0.5f, 0.0f, 1.0f};
        m.specular = {0.3f, 0.3f, 0.3f, 1.0f};
        m.shininess = 64.0f;
        m.transparency = 0.95f;
        m.comment = QStringLiteral("cloth, slightly see-through");
        checkEdit(*doc, setMaterial(doc->content(), 1, m));
        QCOMPARE(doc->content().materials[1], m);
        QVERIFY(!setMaterial(doc->content(), 1, m).changes());
        Material bad = m;
        bad.ambient[2] = 1.5f;
        checkRefused(*doc, setMaterial(doc->content(), 1, bad), "ambient");
        bad = m;
        bad.emissive[0] = std::nanf("");
        checkRefused(*doc, setMaterial(doc->content(), 1, bad), "emissive");
        bad = m;
        bad.shininess = 129.0f;
        checkRefused(*doc, setMaterial(doc->content(), 1, bad), "shininess");
        bad = m;
        bad.transparency = -0.1f;
        checkRefused(*doc, setMaterial(doc->content(), 1, bad), "transparency");
    }

    void texturePathsAreKeptRelativeToTheProject()
    {
        QTemporaryDir dir;
        const QString project = dir.filePath(QStringLiteral("agent.ms3d"));
        const QString image = dir.filePath(QStringLiteral("textures/skin.png"));
        QVERIFY(writePng(image));
        auto doc = documentWith(modelContent());
        checkEdit(*doc,
                  setMaterialTexture(doc->content(), 1, TextureSlot::Texture, image, project));
        QCOMPARE(doc->content().materials[1].texture, QStringLiteral("textures/skin.png"));
        QCOMPARE(resolveTexturePath(doc->content().materials[1].texture, project),
                 QFileInfo(image).absoluteFilePath());
        checkEdit(*doc,
                  setMaterialTexture(doc->content(), 1, TextureSlot::AlphaMap,
                                     dir.filePath(QStringLiteral("../elsewhere/a.png")), project));
        QCOMPARE(doc->content().materials[1].alphaMap, QStringLiteral("../elsewhere/a.png"));
        // Unsaved project: absolute.
        QCOMPARE(storedTexturePath(image, QString()), QFileInfo(image).absoluteFilePath());
        checkEdit(*doc,
                  setMaterialTexture(doc->content(), 1, TextureSlot::Texture, QString(), project));
        QVERIFY(doc->content().materials[1].texture.isEmpty());
        // Paths MS3D cannot hold are refused, saying what to do.
        const QString deep =
            dir.filePath(QString(130, QLatin1Char('d')) + QStringLiteral("/x.png"));
        checkRefused(*doc,
                     setMaterialTexture(doc->content(), 1, TextureSlot::Texture, deep, project),
                     "next to the project");
        checkRefused(*doc,
                     setMaterialTexture(doc->content(), 1, TextureSlot::Texture,
                                        dir.filePath(QStringLiteral("textures/皮.png")), project),
                     "Latin-1");
    }

    void lookupRules()
    {
        QTemporaryDir dir;
        const QString project = dir.filePath(QStringLiteral("agent.ms3d"));
        QVERIFY(writePng(dir.filePath(QStringLiteral("Textures/Skin.PNG"))));
        QVERIFY(writePng(dir.filePath(QStringLiteral("hair.png"))));
        QVERIFY(writePng(dir.filePath(QStringLiteral("maps/eyes.jpg.png"))));
        const QString skin =
            QFileInfo(dir.filePath(QStringLiteral("Textures/Skin.PNG"))).absoluteFilePath();
        const QString hair = QFileInfo(dir.filePath(QStringLiteral("hair.png"))).absoluteFilePath();
        // 1. As stored, then relative to the project.
        QCOMPARE(resolveTexturePath(skin, QString()), skin);
        QCOMPARE(resolveTexturePath(QStringLiteral("Textures/Skin.PNG"), project), skin);
        // 2. The base name, any case, `\` as a separator, beside the project or in textures/.
        QCOMPARE(resolveTexturePath(QStringLiteral("C:\\art\\agent\\skin.png"), project), skin);
        QCOMPARE(resolveTexturePath(QStringLiteral("C:/art/HAIR.PNG"), project), hair);
        QCOMPARE(resolveTexturePath(QStringLiteral(".\\hair.png"), dir.path()), hair);
        // 3. The same stem, another image extension.
        QCOMPARE(resolveTexturePath(QStringLiteral("Hair.tga"), project), hair);
        QCOMPARE(resolveTexturePath(QStringLiteral("D:\\x\\skin.bmp"), project), skin);
        QCOMPARE(resolveTexturePath(QStringLiteral("maps/eyes.jpg.tga"), project),
                 QFileInfo(dir.filePath(QStringLiteral("maps/eyes.jpg.png"))).absoluteFilePath());
        // Nothing to find.
        QVERIFY(resolveTexturePath(QStringLiteral("nose.png"), project).isEmpty());
        QVERIFY(resolveTexturePath(QString(), project).isEmpty());
        QVERIFY(resolveTexturePath(QStringLiteral("skin.png"), QString()).isEmpty());
        // A folder is never a texture.
        QVERIFY(resolveTexturePath(QStringLiteral("Textures"), project).isEmpty());
    }

    void missingFolderAndBrokenTexturesAreReportedOnce()
    {
        QTemporaryDir dir;
        const QString project = dir.filePath(QStringLiteral("agent.ms3d"));
        QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("textures/skin.png")));
        QVERIFY(writeFile(dir.filePath(QStringLiteral("broken.jpg")), "not a JPEG at all"));
        QVERIFY(writePng(dir.filePath(QStringLiteral("ok.png"))));

        const TextureLoad folder = loadTexture(QStringLiteral("textures/skin.png"), project);
        QVERIFY(!folder.ok());
        QVERIFY2(folder.error.contains(QStringLiteral("textures/skin.png")) &&
                     folder.error.contains(QStringLiteral("folder")),
                 qPrintable(folder.error));
        const TextureLoad broken = loadTexture(QStringLiteral("broken.jpg"), project);
        QVERIFY(!broken.ok());
        QVERIFY2(broken.error.contains(QStringLiteral("broken.jpg")) &&
                     broken.error.contains(QStringLiteral("cannot be read")),
                 qPrintable(broken.error));
        const TextureLoad missing = loadTexture(QStringLiteral("C:/work/nose.png"), project);
        QVERIFY2(missing.error.contains(QStringLiteral("C:/work/nose.png")) &&
                     missing.error.contains(QStringLiteral("not found")),
                 qPrintable(missing.error));

        TextureCache cache;
        for (int frame = 0; frame < 3; ++frame) {
            QVERIFY(!cache.texture(QStringLiteral("C:/work/nose.png"), project).ok());
            QVERIFY(!cache.texture(QStringLiteral("broken.jpg"), project).ok());
            QVERIFY(cache.texture(QStringLiteral("ok.png"), project).ok());
        }
        QCOMPARE(cache.takeProblems().size(), 2);
        QVERIFY(cache.takeProblems().isEmpty());
        QCOMPARE(cache.texture(QStringLiteral("ok.png"), project).image.size(), QSize(4, 4));
        cache.clear();
        cache.texture(QStringLiteral("broken.jpg"), project);
        QCOMPARE(cache.takeProblems().size(), 1);
    }

    void everySampleTextureIsFound()
    {
        REQUIRE_SHARED_MS3D(dir);
        // From SOURCES.md ("Textures"): the stored base name → the file shipped in textures/.
        // etex.png (javatest_mech10) is documented as missing.
        const QHash<QString, QString> expected = {
            {QStringLiteral("bird_skin.png"), QStringLiteral("Bird_Skin.png")},
            {QStringLiteral("dwarf.jpg"), QStringLiteral("dwarf.jpg")},
            {QStringLiteral("axe.jpg"), QStringLiteral("axe.jpg")},
            {QStringLiteral("dwarf2.jpg"), QStringLiteral("dwarf2.jpg")},
            {QStringLiteral("nskinbr.jpg"), QStringLiteral("nskinbr.jpg")},
            {QStringLiteral("zombie.jpg"), QStringLiteral("Zombie.jpg")},
            {QStringLiteral("beast1.png"), QStringLiteral("beast1.jpg")},
            {QStringLiteral("woman4-remap-texture.tga"),
             QStringLiteral("Woman4-Remap-texture.png")},
            {QStringLiteral("hair.tga"), QStringLiteral("hair.png")},
        };
        int found = 0, missing = 0;
        QSet<QString> seen;
        for (const QString &name : dir.entryList({QStringLiteral("*.ms3d")}, QDir::Files)) {
            DocumentContent sample;
            QVERIFY2(readSample(dir, name, &sample), qPrintable(name));
            for (const Material &m : sample.materials) {
                if (m.texture.isEmpty())
                    continue;
                QString base = m.texture;
                base.replace(QLatin1Char('\\'), QLatin1Char('/'));
                base = base.section(QLatin1Char('/'), -1).toLower();
                const QString path = resolveTexturePath(m.texture, dir.filePath(name));
                if (base == QLatin1String("etex.png")) {
                    QVERIFY2(path.isEmpty(), qPrintable(path));
                    ++missing;
                    continue;
                }
                QVERIFY2(expected.contains(base), qPrintable(name + ": " + m.texture));
                QCOMPARE(QFileInfo(path).fileName(), expected.value(base));
                QCOMPARE(QFileInfo(path).dir().dirName(), QStringLiteral("textures"));
                const TextureLoad load = loadTexture(m.texture, dir.filePath(name));
                QVERIFY2(load.ok(), qPrintable(load.error));
                seen.insert(expected.value(base));
                ++found;
            }
        }
        QCOMPARE(seen.size(), expected.size()); // every shipped image is used by a sample
        QVERIFY(found >= 10);
        QVERIFY(missing > 0);
    }

    void progressiveJpegAndPngWithAlphaDecode()
    {
        REQUIRE_SHARED_MS3D(dir);
        const QString textures = dir.filePath(QStringLiteral("textures"));
        // SOURCES.md: dwarf.jpg, axe.jpg, dwarf2.jpg (512²) and beast1.jpg (1024²) are
        // progressive JPEGs; hair.png is 512 × 256 RGBA.
        for (const auto &[file, size] :
             {std::pair{"dwarf.jpg", QSize(512, 512)}, std::pair{"axe.jpg", QSize(512, 512)},
              std::pair{"dwarf2.jpg", QSize(512, 512)},
              std::pair{"beast1.jpg", QSize(1024, 1024)}}) {
            QFile raw(QDir(textures).filePath(QLatin1String(file)));
            QVERIFY(raw.open(QIODevice::ReadOnly));
            const QByteArray bytes = raw.readAll();
            QVERIFY2(bytes.contains("\xff\xc2"), file); // SOF2: progressive
            const TextureLoad load = loadTexture(QLatin1String(file), dir.filePath("x.ms3d"));
            QVERIFY2(load.ok(), qPrintable(load.error));
            QCOMPARE(load.image.size(), size);
        }
        const TextureLoad hair = loadTexture(QStringLiteral("Hair.tga"), dir.path());
        QVERIFY2(hair.ok(), qPrintable(hair.error));
        QCOMPARE(hair.image.size(), QSize(512, 256));
        QVERIFY(hair.image.hasAlphaChannel());
        bool translucent = false;
        for (int y = 0; y < hair.image.height() && !translucent; y += 4)
            for (int x = 0; x < hair.image.width() && !translucent; x += 4)
                translucent = qAlpha(hair.image.pixel(x, y)) < 255;
        QVERIFY(translucent);
    }
};

QTEST_MAIN(TestMaterialOperations)
#include "tst_materialoperations.moc"
