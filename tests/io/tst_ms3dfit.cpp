// What MS3D cannot hold and making a document fit (issue 10 §2): every problem is listed with
// what does not fit; the planned fix renames (é stays, Cyrillic transliterated, the rest
// replaced, joints unique), shortens texture paths and quantises weights, after which the save
// succeeds; what only another format can hold stays listed.

#include "../model/generatedmeshes.h"

#include "model/documentcontent.h"
#include "model/io/ms3dfit.h"
#include "model/io/ms3dformat.h"
#include "model/io/ms3dnames.h"
#include "model/meshproperties.h"

#include <QTemporaryDir>
#include <QTest>

using namespace marionette;

namespace {

DocumentContent project()
{
    DocumentContent c = testmeshes::riggedBody(8, 6, false);
    c.groups.resize(1);
    c.groups[0].name = QStringLiteral("a_character_base_mesh_version_02");
    c.materials.resize(2);
    c.materials[0].name = QStringLiteral("кожа");
    c.materials[1].name = QStringLiteral("crème brûlée");
    c.materials[1].texture =
        QStringLiteral("C:/") + QString(130, QLatin1Char('x')) + QStringLiteral("/skin.png");
    c.groups[0].materialIndex = 0;
    std::vector<RigJoint> joints = c.rig.joints();
    joints[2].name = joints[1].name; // a duplicate
    QString error;
    if (!c.rig.setJoints(joints, &error))
        qFatal("%s", qPrintable(error));
    auto weights = meshprops::weights(c.mesh);
    const std::pair<JointId, float> pairs[] = {{joints[0].id, 0.333f}, {joints[1].id, 0.667f}};
    weights[0] = SkinInfluences::fromPairs(pairs); // not whole percents
    return c;
}

bool has(const std::vector<Ms3dFitProblem> &problems, Ms3dFitProblem::Kind kind)
{
    return std::any_of(problems.begin(), problems.end(),
                       [kind](const Ms3dFitProblem &p) { return p.kind == kind; });
}

} // namespace

class TestMs3dFit : public QObject
{
    Q_OBJECT

private slots:
    void names()
    {
        QCOMPARE(Ms3dNames::safe(QStringLiteral("café")), QStringLiteral("café"));
        QCOMPARE(Ms3dNames::safe(QStringLiteral("модель")), QStringLiteral("model"));
        QCOMPARE(Ms3dNames::safe(QStringLiteral("Щука")), QStringLiteral("Shchuka"));
        QCOMPARE(Ms3dNames::safe(QStringLiteral("Łódź")), QStringLiteral("_ódz"));
        QCOMPARE(Ms3dNames::safe(QStringLiteral("őr")), QStringLiteral("or"));
        QCOMPARE(Ms3dNames::safe(QStringLiteral("σώμα")), QStringLiteral("soma"));
        QCOMPARE(Ms3dNames::safe(QStringLiteral("脚")), QStringLiteral("_"));
        QCOMPARE(Ms3dNames::safe(QString(40, QLatin1Char('a'))).size(), 31);
        QStringList renamed;
        const QStringList unique =
            Ms3dNames::fixed({QStringLiteral("B"), QStringLiteral("B"), QStringLiteral("B.001"),
                              QString(31, QLatin1Char('c')), QString(31, QLatin1Char('c'))},
                             true, &renamed);
        QCOMPARE(unique[0], QStringLiteral("B"));
        QCOMPARE(unique[1], QStringLiteral("B.002")); // B.001 is taken by the third
        QCOMPARE(unique[2], QStringLiteral("B.001"));
        QCOMPARE(unique[4], QString(27, QLatin1Char('c')) + QStringLiteral(".001"));
        QCOMPARE(renamed.size(), 2);
    }

    void problemsAreListedAndFixed()
    {
        DocumentContent c = project();
        const std::vector<Ms3dFitProblem> problems = ms3dFitProblems(c);
        using Kind = Ms3dFitProblem::Kind;
        for (Kind kind : {Kind::GroupName, Kind::MaterialName, Kind::JointName, Kind::TexturePath,
                          Kind::Weights})
            QVERIFY2(has(problems, kind), qPrintable(QString::number(int(kind))));
        QVERIFY(std::all_of(problems.begin(), problems.end(),
                            [](const Ms3dFitProblem &p) { return p.fixable; }));
        QTemporaryDir dir;
        IoError error;
        QVERIFY(!Ms3dFormat().write(dir.filePath("p.ms3d"), c, {}, &error, nullptr));

        const Ms3dFit fit = planMs3dFit(c);
        QVERIFY(fit.report.size() >= 5);
        applyMs3dFit(fit, &c);
        QVERIFY(ms3dFitProblems(c).empty());
        QCOMPARE(c.groups[0].name, QStringLiteral("a_character_base_mesh_version_0"));
        QCOMPARE(c.materials[0].name, QStringLiteral("kozha"));
        QCOMPARE(c.materials[1].name, QStringLiteral("crème brûlée"));
        QCOMPARE(c.materials[1].texture, QStringLiteral("skin.png"));
        QCOMPARE(c.rig.joints()[2].name, c.rig.joints()[1].name + QStringLiteral(".001"));
        QVERIFY2(Ms3dFormat().write(dir.filePath("p.ms3d"), c, {}, &error, nullptr),
                 qPrintable(error.message()));
        QVERIFY(planMs3dFit(c).isEmpty());
    }

    void countsBeyondTheFormatAreNotFixable()
    {
        DocumentContent c;
        c.mesh = testmeshes::wavySheet(300, 230); // 69,000 vertices
        c.groups.resize(1);
        const std::vector<Ms3dFitProblem> problems = ms3dFitProblems(c);
        QVERIFY(has(problems, Ms3dFitProblem::Kind::Vertices));
        QVERIFY(has(problems, Ms3dFitProblem::Kind::Triangles));
        for (const Ms3dFitProblem &p : problems) {
            if (p.kind == Ms3dFitProblem::Kind::Vertices) {
                QVERIFY(!p.fixable);
                QVERIFY2(p.description.contains(QStringLiteral("65534")),
                         qPrintable(p.description));
            }
        }
        applyMs3dFit(planMs3dFit(c), &c);
        QVERIFY(has(ms3dFitProblems(c), Ms3dFitProblem::Kind::Vertices));
    }
};

QTEST_GUILESS_MAIN(TestMs3dFit)
#include "tst_ms3dfit.moc"
