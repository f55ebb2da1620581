// Groups (issue 9 §3, model side): regroup, split, duplicate, delete, assign a material, rename
// with MS3D's name rules as typed, comment, hide and show. Each one undo step restoring the
// exact fingerprint, each result an exact MS3D round trip.
#include "modellingtestsupport.h"

#include "model/modelling/groupoperations.h"
#include "model/modelling/ms3dnames.h"
#include "model/modelling/ms3dnamevalidator.h"
#include "model/modelling/primitives.h"

using namespace marionette;
using namespace marionette::testing;

namespace {

/// Two boxes apart in one group "boxes" (material 0), and a sphere in its own group.
DocumentContent twoBoxes()
{
    DocumentContent c = modelContent(6, 3);
    c.mesh = Mesh();
    c.groups.clear();
    c.rig = Rig();
    MeshEditResult a = addBox(c, {}, {});
    PrimitivePlacement second;
    second.centre = {3, 0, 0};
    second.group = 0;
    DocumentContent step;
    step.mesh = a.part->mesh;
    step.groups = a.part->groups;
    step.materials = c.materials;
    MeshEditResult b = addBox(step, {}, second);
    step.mesh = b.part->mesh;
    step.groups = b.part->groups;
    step.groups[0].name = QStringLiteral("boxes");
    step.groups[0].materialIndex = 0;
    MeshEditResult s = addSphere(step, {}, {});
    step.mesh = s.part->mesh;
    step.groups = s.part->groups;
    return canonical(step);
}

int groupOf(const Document &doc, int face)
{
    return meshprops::faceGroup(doc.mesh())[face];
}

} // namespace

class TestGroupOperations : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void regroupMakesAGroupFromFaces()
    {
        auto doc = documentWith(twoBoxes());
        const std::vector<int> some = {0, 1, 2, 3};
        MeshEditResult result = regroupFaces(doc->content(), some);
        QCOMPARE(result.group, 2);
        QCOMPARE(result.faces, some);
        checkEdit(*doc, std::move(result));
        const auto &groups = doc->content().groups;
        QCOMPARE(groups.size(), size_t(3));
        QCOMPARE(groups[2].name, QStringLiteral("Regroup01"));
        QCOMPARE(groups[2].materialIndex, 0); // the faces' group had material 0
        for (int f : some)
            QCOMPARE(groupOf(*doc, f), 2);
        QCOMPARE(facesOfGroup(doc->content(), 2), some);
        // Regrouping every face of the sphere empties its group, which goes.
        const std::vector<int> sphere = facesOfGroup(doc->content(), 1);
        checkEdit(*doc, regroupFaces(doc->content(), sphere, QStringLiteral("head")));
        QCOMPARE(doc->content().groups.size(), size_t(3));
        QCOMPARE(doc->content().groups.back().name, QStringLiteral("head"));
        QCOMPARE(doc->content().groups.back().materialIndex, -1);
        QCOMPARE(facesOfGroup(doc->content(), 2), sphere);
        checkRefused(*doc, regroupFaces(doc->content(), std::vector<int>{}), "select");
        checkRefused(*doc, regroupFaces(doc->content(), some, QString(40, QLatin1Char('x'))),
                     "at most 31");
    }

    void splitByConnectedParts()
    {
        auto doc = documentWith(twoBoxes());
        checkEdit(*doc, splitGroup(doc->content(), 0));
        const auto &groups = doc->content().groups;
        QCOMPARE(groups.size(), size_t(3));
        QCOMPARE(groups[2].name, QStringLiteral("boxes_2"));
        QCOMPARE(groups[2].materialIndex, 0);
        QCOMPARE(facesOfGroup(doc->content(), 0).size(), size_t(12));
        QCOMPARE(facesOfGroup(doc->content(), 2).size(), size_t(12));
        // Every face of the new group is on the second box (x > 1).
        for (int f : facesOfGroup(doc->content(), 2))
            for (auto v : doc->mesh().fv_range(OpenMesh::FaceHandle(f)))
                QVERIFY(point(doc->mesh(), v.idx()).x() > 1.0);
        checkRefused(*doc, splitGroup(doc->content(), 1), "one piece");
        checkRefused(*doc, splitGroup(doc->content(), 7), "does not exist");
    }

    void duplicateAndDeleteGroups()
    {
        auto doc = documentWith(twoBoxes());
        const size_t vertices = doc->mesh().n_vertices();
        MeshEditResult copy = duplicateGroup(doc->content(), 1);
        QCOMPARE(copy.faces.size(), size_t(120));
        checkEdit(*doc, std::move(copy));
        QCOMPARE(doc->content().groups[2].name, QStringLiteral("Sphere02"));
        QCOMPARE(doc->mesh().n_vertices(), vertices + 62);
        checkEdit(*doc, deleteGroup(doc->content(), 0));
        QCOMPARE(doc->content().groups.size(), size_t(2));
        QCOMPARE(doc->mesh().n_vertices(), size_t(2 * 62));
        QCOMPARE(doc->mesh().n_faces(), size_t(240));
        QCOMPARE(facesOfGroup(doc->content(), 1).size(), size_t(120));
        checkRefused(*doc, deleteGroup(doc->content(), -1), "does not exist");
    }

    void renameCommentHideAssign()
    {
        auto doc = documentWith(twoBoxes());
        checkEdit(*doc, renameGroup(doc->content(), 1, QStringLiteral("Kopf")));
        QCOMPARE(doc->content().groups[1].name, QStringLiteral("Kopf"));
        QVERIFY(!renameGroup(doc->content(), 1, QStringLiteral("Kopf")).changes());
        checkEdit(*doc, setGroupComment(doc->content(), 1, QStringLiteral("façade\nline two")));
        QCOMPARE(doc->content().groups[1].comment, QStringLiteral("façade\nline two"));
        checkEdit(*doc, setGroupHidden(doc->content(), 1, true));
        QCOMPARE(doc->content().groups[1].flags & kGroupHidden, int(kGroupHidden));
        QVERIFY(!setGroupHidden(doc->content(), 1, true).changes());
        checkEdit(*doc, setGroupHidden(doc->content(), 1, false));
        QCOMPARE(doc->content().groups[1].flags & kGroupHidden, 0);
        checkEdit(*doc, assignMaterial(doc->content(), 1, 1));
        QCOMPARE(doc->content().groups[1].materialIndex, 1);
        checkEdit(*doc, assignMaterial(doc->content(), 1, -1));
        checkRefused(*doc, assignMaterial(doc->content(), 1, 2), "material");
        checkRefused(*doc, setGroupComment(doc->content(), 1, QStringLiteral("∑")), "Latin-1");
        checkRefused(*doc, renameGroup(doc->content(), 4, QStringLiteral("x")), "exist");
    }

    void namesMs3dCannotStoreAreRefusedWithAFix()
    {
        auto doc = documentWith(twoBoxes());
        const QString tooLong = QStringLiteral("left_upper_arm_with_a_long_name_42");
        MeshEditResult result = renameGroup(doc->content(), 0, tooLong);
        QVERIFY(result.error.contains(QStringLiteral("31")));
        QVERIFY(result.error.contains(tooLong.left(31))); // the fix it offers
        checkRefused(*doc, std::move(result));
        MeshEditResult greek = renameGroup(doc->content(), 0, QStringLiteral("κεφάλι"));
        QVERIFY(greek.error.contains(QStringLiteral("Latin-1")));
        checkRefused(*doc, std::move(greek));
        checkRefused(*doc, renameGroup(doc->content(), 0, QStringLiteral("  ")), "empty");
        checkRefused(*doc, renameGroup(doc->content(), 0, QStringLiteral("tab\there")),
                     "cannot store");
        // What the message proposes can always be stored.
        for (const QString &name : {tooLong, QStringLiteral("κεφάλι"), QStringLiteral("Łódź ő ﬁ"),
                                    QStringLiteral("tab\there"), QStringLiteral("日本")}) {
            const QString fixed = storableMs3dName(name);
            QVERIFY2(ms3dNameProblem(fixed, Ms3dNameKind::Group).isEmpty(), qPrintable(fixed));
        }
        QCOMPARE(storableMs3dName(QStringLiteral("Łódź ő ﬁ")), QStringLiteral("_ódz o fi"));
        checkEdit(*doc, renameGroup(doc->content(), 0, storableMs3dName(tooLong)));
    }

    void theValidatorChecksEachKeystroke()
    {
        Ms3dNameValidator validator(Ms3dNameKind::Group);
        int pos = 0;
        QString text = QStringLiteral("torso");
        QCOMPARE(validator.validate(text, pos), QValidator::Acceptable);
        text = QStringLiteral("torsö ÿ");
        QCOMPARE(validator.validate(text, pos), QValidator::Acceptable); // Latin-1
        text = QString();
        QCOMPARE(validator.validate(text, pos), QValidator::Intermediate);
        text = QStringLiteral("tors\u0151"); // ő is not Latin-1
        QCOMPARE(validator.validate(text, pos), QValidator::Invalid);
        text = QString(31, QLatin1Char('a'));
        QCOMPARE(validator.validate(text, pos), QValidator::Acceptable);
        text += QLatin1Char('a');
        QCOMPARE(validator.validate(text, pos), QValidator::Invalid);
        QString pasted = QStringLiteral("Łódź");
        validator.fixup(pasted);
        QCOMPARE(validator.validate(pasted, pos), QValidator::Acceptable);
        QVERIFY(!validator.problem(QStringLiteral("\u0151")).isEmpty());
    }
};

QTEST_MAIN(TestGroupOperations)
#include "tst_groupoperations.moc"
