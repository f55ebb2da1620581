// The two commands that wrap the H-Anim code: ApplyHanimTemplateCommand and PlaceAtOriginCommand.
// Redo -> undo -> redo compares the whole document; the specific change is checked against the
// placement transform with the test's own arithmetic. Uses the built-in sample humanoid (generated
// in code, no ../shared).
#include "commandtestsupport.h"

#include "model/commands/applyhanimtemplatecommand.h"
#include "model/commands/placeatorigincommand.h"
#include "model/hanim/hanimtemplate.h"
#include "model/hanim/samplehumanoid.h"

#include "kinematics/rotation.h"

#include <QTest>
#include <QUndoStack>

#include <cmath>
#include <memory>

using namespace marionette;
using namespace marionette::testing;

namespace {

/// "Imported from another tool": Z-up (turned -90° about X), in centimetres, off the origin.
Eigen::Matrix4d importTransform()
{
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = 100.0 * rotationX(-std::numbers::pi / 2);
    m.topRightCorner<3, 1>() = Eigen::Vector3d(30.0, -12.0, 250.0);
    return m;
}

/// Applies `m` to every point and (rotation only) to every normal, with the test's own loop.
void moveMesh(Mesh &mesh, const Eigen::Matrix4d &m)
{
    const Eigen::Matrix3d r = m.topLeftCorner<3, 3>() / m.topLeftCorner<3, 3>().col(0).norm();
    auto apply = [](const Eigen::Matrix3d &a, const Eigen::Vector3d &t, const OpenMesh::Vec3f &p) {
        const Eigen::Vector3d q = a * Eigen::Vector3d(p[0], p[1], p[2]) + t;
        return OpenMesh::Vec3f(float(q.x()), float(q.y()), float(q.z()));
    };
    const Eigen::Matrix3d linear = m.topLeftCorner<3, 3>();
    const Eigen::Vector3d t = m.topRightCorner<3, 1>();
    for (auto v : mesh.vertices()) {
        mesh.set_point(v, apply(linear, t, mesh.point(v)));
        mesh.set_normal(v, apply(r, Eigen::Vector3d::Zero(), mesh.normal(v)));
    }
    for (auto f : mesh.faces())
        mesh.set_normal(f, apply(r, Eigen::Vector3d::Zero(), mesh.normal(f)));
    for (auto h : mesh.halfedges())
        mesh.set_normal(h, apply(r, Eigen::Vector3d::Zero(), mesh.normal(h)));
}

Eigen::Vector3d toEigen(const OpenMesh::Vec3f &p)
{
    return {p[0], p[1], p[2]};
}

/// Every point is T·p and every normal R·n (unit) of the mesh before, to float precision.
void checkMeshMoved(const Mesh &before, const Mesh &after, const Eigen::Matrix4d &t)
{
    QCOMPARE(after.n_vertices(), before.n_vertices());
    const Eigen::Matrix3d linear = t.topLeftCorner<3, 3>();
    const double scale = linear.col(0).norm();
    const Eigen::Matrix3d r = linear / scale;
    double extent = 0.0;
    for (auto v : after.vertices())
        extent = std::max(extent, toEigen(after.point(v)).cwiseAbs().maxCoeff());
    for (auto v : before.vertices()) {
        const Eigen::Vector3d expected =
            linear * toEigen(before.point(v)) + t.topRightCorner<3, 1>();
        QVERIFY((toEigen(after.point(v)) - expected).norm() <= 1e-6 * extent);
        const Eigen::Vector3d n = toEigen(after.normal(v));
        QVERIFY((n - r * toEigen(before.normal(v))).norm() < 1e-6);
        QVERIFY(std::abs(n.norm() - toEigen(before.normal(v)).norm()) < 1e-6); // not scaled
    }
    for (auto f : before.faces())
        QVERIFY((toEigen(after.normal(f)) - r * toEigen(before.normal(f))).norm() < 1e-6);
    for (auto h : before.halfedges())
        QVERIFY((toEigen(after.normal(h)) - r * toEigen(before.normal(h))).norm() < 1e-6);
}

} // namespace

class TestHanimCommands : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void applyTemplateWithoutFitting();
    void applyTemplateFittedToMesh();
    void applyTemplateRefusals();
    void placeAtOriginFitsAnUnplacedTemplateRig();
    void placeAtOriginMovesOtherRigsWithTheMesh();
    void placeAtOriginRefusals();
};

void TestHanimCommands::applyTemplateWithoutFitting()
{
    HanimTemplate loa1;
    QString error;
    QVERIFY2(HanimTemplate::load(QStringLiteral("loa1"), &loa1, &error), qPrintable(error));
    Document doc;
    doc.resetContent(makeContent());
    const QByteArray a = doc.fingerprint();
    const Rig oldRig = doc.rig();
    const Eigen::Vector3d oldFirstPoint = toEigen(doc.mesh().point(OpenMesh::VertexHandle(0)));

    PUSH(std::make_unique<ApplyHanimTemplateCommand>(&doc, loa1, false));
    const Rig &rig = doc.rig();
    QCOMPARE(rig.jointCount(), int(loa1.joints.size()));
    const Rig expected = loa1.toRig();
    const std::vector<Eigen::Vector3d> expectedWorld = expected.restWorldPositions();
    const std::vector<Eigen::Vector3d> world = rig.restWorldPositions();
    for (const RigJoint &j : expected.joints()) {
        const JointId id = rig.findByName(j.name);
        QVERIFY2(id.isValid(), qPrintable(j.name));
        QCOMPARE(rig.joint(id)->hanimName, j.hanimName);
        QVERIFY(!oldRig.joint(id)); // a fresh id, never one of the old joints'
        QVERIFY((world[rig.indexOf(id)] - expectedWorld[expected.indexOf(j.id)]).norm() < 1e-12);
        QVERIFY(rig.joint(id)->limits == j.limits);
    }
    for (const SkinInfluences &w : meshprops::weights(doc.mesh()))
        QVERIFY(w.isEmpty());
    QVERIFY(doc.content().animation.keys.isEmpty());
    QCOMPARE(doc.content().hanimTemplate, QStringLiteral("loa1"));
    QVERIFY(!doc.content().inHanimFrame);
    QCOMPARE(toEigen(doc.mesh().point(OpenMesh::VertexHandle(0))), oldFirstPoint); // not moved
    checkUndoRedo(doc, a);

    // Same through the id-loading constructor.
    doc.undoStack()->undo();
    PUSH(std::make_unique<ApplyHanimTemplateCommand>(&doc, QStringLiteral("paper14"), false));
    QCOMPARE(doc.content().hanimTemplate, QStringLiteral("paper14"));
    checkUndoRedo(doc, a);
}

void TestHanimCommands::applyTemplateFittedToMesh()
{
    DocumentContent content = makeSampleHumanoid();
    QVERIFY2(content.mesh.n_faces() > 0, "the sample humanoid could not be generated");
    moveMesh(content.mesh, importTransform());
    content.hanimTemplate.clear();
    content.inHanimFrame = false;
    content.unitsPerMetre = 100.0;
    Document doc;
    doc.resetContent(content);
    const QByteArray a = doc.fingerprint();

    PlaceAtOriginOptions options;
    options.scaleToMetres = true;
    auto command =
        std::make_unique<ApplyHanimTemplateCommand>(&doc, QStringLiteral("loa1"), true, options);
    QVERIFY(!command->notes().isEmpty());
    PUSH(std::move(command));
    QVERIFY(doc.content().inHanimFrame);
    QCOMPARE(doc.content().unitsPerMetre, 1.0);
    QCOMPARE(doc.content().hanimTemplate, QStringLiteral("loa1"));
    // Placed: soles on y = 0, about the template's height (metres), and the rig inside it.
    float minY = 1e9f, maxY = -1e9f;
    for (auto v : doc.mesh().vertices()) {
        minY = std::min(minY, doc.mesh().point(v)[1]);
        maxY = std::max(maxY, doc.mesh().point(v)[1]);
    }
    QVERIFY(std::abs(minY) < 1e-4f);
    QVERIFY(std::abs(maxY - 1.75f) < 0.05f);
    for (const Eigen::Vector3d &p : doc.rig().restWorldPositions())
        QVERIFY(p.y() > minY - 1e-6 && p.y() < maxY + 1e-6);
    for (const SkinInfluences &w : meshprops::weights(doc.mesh()))
        QVERIFY(w.isEmpty());
    checkUndoRedo(doc, a);
}

void TestHanimCommands::applyTemplateRefusals()
{
    Document doc;
    doc.resetContent(makeContent());
    const QByteArray a = doc.fingerprint();
    QString error;
    QVERIFY(!pushCommand(std::make_unique<ApplyHanimTemplateCommand>(&doc, QStringLiteral("loa9")),
                         &error));
    QVERIFY(!error.isEmpty());
    QVERIFY(
        !pushCommand(std::make_unique<ApplyHanimTemplateCommand>(&doc, HanimTemplate{}), &error));
    QVERIFY(!error.isEmpty());
    QVERIFY(doc.fingerprint() == a);
    QCOMPARE(doc.undoStack()->count(), 0);
}

void TestHanimCommands::placeAtOriginFitsAnUnplacedTemplateRig()
{
    HanimTemplate loa1;
    QVERIFY(HanimTemplate::load(QStringLiteral("loa1"), &loa1, nullptr));
    DocumentContent content = makeSampleHumanoid();
    QVERIFY(content.mesh.n_faces() > 0);
    moveMesh(content.mesh, importTransform());
    content.rig = loa1.toRig(); // applied, not yet placed: still in template coordinates
    content.inHanimFrame = false;
    Document doc;
    doc.resetContent(content);
    const QByteArray a = doc.fingerprint();
    const Mesh meshBefore = doc.mesh();
    const std::vector<SkinInfluences> weightsBefore(meshprops::weights(doc.mesh()).begin(),
                                                    meshprops::weights(doc.mesh()).end());

    PlaceAtOriginOptions options;
    options.scaleToMetres = true;
    const PlaceAtOriginResult placement = PlaceAtOriginCommand::computePlacement(doc, options);
    QVERIFY2(placement.ok, qPrintable(placement.error));
    QVERIFY(!placement.rig.isEmpty());
    PUSH(std::make_unique<PlaceAtOriginCommand>(&doc, placement, options));
    checkMeshMoved(meshBefore, doc.mesh(), placement.transform);
    QVERIFY(doc.rig() == placement.rig);
    QVERIFY(doc.content().inHanimFrame);
    QCOMPARE(doc.content().unitsPerMetre, 1.0);
    // Same vertices, same joint ids: the weights stay valid and untouched.
    const auto weights = meshprops::weights(doc.mesh());
    QVERIFY(std::equal(weights.begin(), weights.end(), weightsBefore.begin(), weightsBefore.end()));
    checkUndoRedo(doc, a);
}

void TestHanimCommands::placeAtOriginMovesOtherRigsWithTheMesh()
{
    DocumentContent content = makeSampleHumanoid();
    QVERIFY(content.mesh.n_faces() > 0);
    // A rig that came with the file (no template): it must move rigidly with the mesh.
    const Eigen::Matrix4d m = importTransform();
    moveMesh(content.mesh, m);
    content.rig = makeRig();
    content.hanimTemplate.clear();
    content.inHanimFrame = false;
    content.unitsPerMetre = 100.0;
    Document doc;
    doc.resetContent(content);
    const QByteArray a = doc.fingerprint();
    const Mesh meshBefore = doc.mesh();
    const std::vector<Eigen::Matrix4d> worldBefore = doc.rig().restWorldMatrices();

    auto command = PlaceAtOriginCommand::create(&doc);
    PlaceAtOriginOptions options;
    const PlaceAtOriginResult placement = PlaceAtOriginCommand::computePlacement(doc, options);
    QVERIFY(placement.ok);
    QVERIFY(placement.rig.isEmpty());
    PUSH(std::move(command));
    checkMeshMoved(meshBefore, doc.mesh(), placement.transform);
    const Eigen::Matrix4d &t = placement.transform;
    const Eigen::Matrix3d r = t.topLeftCorner<3, 3>() / t.topLeftCorner<3, 3>().col(0).norm();
    const std::vector<Eigen::Matrix4d> worldAfter = doc.rig().restWorldMatrices();
    for (size_t i = 0; i < worldBefore.size(); ++i) {
        const Eigen::Vector3d expected =
            t.topLeftCorner<3, 3>() * worldBefore[i].topRightCorner<3, 1>() +
            t.topRightCorner<3, 1>();
        QVERIFY((worldAfter[i].topRightCorner<3, 1>() - expected).norm() < 1e-9);
        QVERIFY((worldAfter[i].topLeftCorner<3, 3>() - r * worldBefore[i].topLeftCorner<3, 3>())
                    .cwiseAbs()
                    .maxCoeff() < 1e-9);
    }
    QCOMPARE(doc.content().unitsPerMetre, 100.0); // not scaled: the declared units stay
    QVERIFY(doc.content().inHanimFrame);
    checkUndoRedo(doc, a);
}

void TestHanimCommands::placeAtOriginRefusals()
{
    Document doc; // no mesh
    QString error;
    QVERIFY(!pushCommand(PlaceAtOriginCommand::create(&doc), &error));
    QVERIFY(!error.isEmpty());

    doc.resetContent(makeSampleHumanoid());
    const QByteArray a = doc.fingerprint();
    PlaceAtOriginResult foreign = PlaceAtOriginCommand::computePlacement(doc);
    QVERIFY(foreign.ok);
    foreign.rig = makeRig(); // not this document's joints
    QVERIFY(!pushCommand(
        std::make_unique<PlaceAtOriginCommand>(&doc, foreign, PlaceAtOriginOptions{}), &error));
    QVERIFY(!error.isEmpty());
    PlaceAtOriginResult failed;
    failed.error = QStringLiteral("no feet");
    QVERIFY(!pushCommand(
        std::make_unique<PlaceAtOriginCommand>(&doc, failed, PlaceAtOriginOptions{}), &error));
    QCOMPARE(error, QStringLiteral("no feet"));
    QVERIFY(doc.fingerprint() == a);
}

QTEST_GUILESS_MAIN(TestHanimCommands)
#include "tst_hanimcommands.moc"
