// The mesh, weight, pose and reference-image commands, change events and pushing rules:
// redo -> undo -> redo compares the whole document (Document::fingerprint), plus the specific
// change each command makes, refusals and merging. Joint commands: tst_jointcommands.cpp.
#include "commandtestsupport.h"

#include "model/commands/addjointcommand.h"
#include "model/commands/addreferenceimagecommand.h"
#include "model/commands/importmeshcommand.h"
#include "model/commands/jointmirror.h"
#include "model/commands/movejointcommand.h"
#include "model/commands/removejointcommand.h"
#include "model/commands/removereferenceimagecommand.h"
#include "model/commands/renamejointcommand.h"
#include "model/commands/reparentjointcommand.h"
#include "model/commands/setdoflimitscommand.h"
#include "model/commands/setjointpropertiescommand.h"
#include "model/commands/setposecommand.h"
#include "model/commands/setreferenceimagecommand.h"
#include "model/commands/setrestrotationcommand.h"
#include "model/commands/setweightscommand.h"
#include "model/undohistory.h"

#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <cmath>
#include <limits>
#include <memory>

using namespace marionette;
using namespace marionette::testing;

class TestCommands : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void importMesh();
    void importMeshIntoDocumentWithoutRig();
    void importEmptyMeshIsRefused();
    void setWeights();
    void setWeightsMapsDuplicatesToSources();
    void setWeightsOnMeshWithoutWeights();
    void setWeightsRefusals();
    void setWeightsStrokeMerges();
    void setWeightsDifferentStrokesDoNotMerge();
    void setPoseClamped();
    void setPoseUnclampedAndDragMerge();
    void addReferenceImage();
    void setReferenceImage();
    void setReferenceImageDragMerges();
    void setReferenceImageRefusals();
    void removeReferenceImage();
    void changeEvents();
    void obsoleteCommandPushedDirectly();
    void pushCommandKeepsRedoHistoryOnRefusal();
};

void TestCommands::initTestCase()
{
    qRegisterMetaType<marionette::ChangeEvent>();
}

// --- Mesh ---

void TestCommands::importMesh()
{
    auto doc = makeDocument();
    const DocumentContent before = doc->content();
    const QByteArray a = doc->fingerprint();

    DocumentContent imported;
    imported.mesh = makeMesh(1.0f, 9);    // a different vertex count
    weightMesh(imported.mesh, makeRig()); // weights of another file's joints: must be dropped
    Material steel;
    steel.name = QStringLiteral("steel");
    imported.materials = {steel, steel};
    imported.rig = makeRig(); // not taken
    PUSH(std::make_unique<ImportMeshCommand>(doc.get(), imported, QStringLiteral("robot.obj")));

    QCOMPARE(doc->undoStack()->undoText(), QStringLiteral("Import mesh robot.obj"));
    QCOMPARE(int(doc->mesh().n_vertices()), int(imported.mesh.n_vertices()));
    QCOMPARE(doc->mesh().point(OpenMesh::VertexHandle(0))[0],
             imported.mesh.point(OpenMesh::VertexHandle(0))[0]);
    for (const SkinInfluences &w : meshprops::weights(doc->mesh()))
        QVERIFY(w.isEmpty());
    QCOMPARE(doc->content().materials.size(), size_t(2));
    QVERIFY(doc->content().groups.empty());
    QVERIFY(doc->rig() == before.rig);
    QVERIFY(doc->content().animation == before.animation);
    QVERIFY(doc->referenceImages() == before.referenceImages);
    checkUndoRedo(*doc, a);

    doc->undoStack()->undo();
    // The old weights came back with the old mesh.
    const auto weights = meshprops::weights(doc->mesh());
    QCOMPARE(weights[0].weightOf(idOf(*doc, "l_knee")), 0.75f);
}

void TestCommands::importMeshIntoDocumentWithoutRig()
{
    Document doc;
    DocumentContent content;
    content.mesh = makeMesh();
    content.referenceImages.push_back(makeReferenceImage(1, "front.png"));
    doc.resetContent(content);
    const QByteArray a = doc.fingerprint();
    PUSH(std::make_unique<ImportMeshCommand>(&doc, makeMesh(3.0f), std::vector<MeshGroup>{},
                                             std::vector<Material>{}, QStringLiteral("b.obj")));
    QVERIFY(doc.rig().isEmpty());
    QVERIFY(doc.referenceImages() == content.referenceImages);
    QCOMPARE(doc.mesh().point(OpenMesh::VertexHandle(0))[0], -0.2f + 3.0f);
    checkUndoRedo(doc, a);
}

void TestCommands::importEmptyMeshIsRefused()
{
    auto doc = makeDocument();
    REFUSE(*doc, std::make_unique<ImportMeshCommand>(doc.get(), DocumentContent{},
                                                     QStringLiteral("empty.obj")));
}

// --- Weights ---

void TestCommands::setWeights()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId head = idOf(*doc, "skullbase");
    const JointId arm = idOf(*doc, "l_arm");
    const std::pair<JointId, float> pairs[] = {{head, 0.25f}, {arm, 0.75f}};
    const SkinInfluences blend = SkinInfluences::fromPairs(pairs);
    PUSH(std::make_unique<SetWeightsCommand>(
        doc.get(), std::vector<int>{14, 15, 2},
        std::vector<SkinInfluences>{blend, blend, SkinInfluences{}}));
    const auto weights = meshprops::weights(doc->mesh());
    QVERIFY(weights[14] == blend);
    QVERIFY(weights[15] == blend);
    QVERIFY(weights[2].isEmpty());
    QCOMPARE(doc->undoStack()->undoText(), QStringLiteral("Set weights"));
    checkUndoRedo(*doc, a);

    // Thirds are stored as MS3D stores them (whole percents), so a save and reload keeps them.
    const QByteArray b = doc->fingerprint();
    const std::pair<JointId, float> thirds[] = {{head, 1.0f}, {arm, 2.0f}};
    const SkinInfluences third = SkinInfluences::fromPairs(thirds);
    PUSH(std::make_unique<SetWeightsCommand>(doc.get(), std::vector<int>{5},
                                             std::vector<SkinInfluences>{third}));
    const SkinInfluences stored = meshprops::weights(doc->mesh())[5];
    QVERIFY(!(stored == third));
    QVERIFY(stored == third.quantisedToPercent());
    QCOMPARE(stored.weightOf(arm), 0.67f);
    checkUndoRedo(*doc, b);
}

void TestCommands::setWeightsMapsDuplicatesToSources()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    QCOMPARE(meshprops::sourceVertexCount(doc->mesh()), 16);
    QCOMPARE(int(doc->mesh().n_vertices()), 19);
    const SkinInfluences arm = SkinInfluences::single(idOf(*doc, "r_arm"));
    // Vertex 18 is a corner copy of vertex 3: painting it paints vertex 3 (and all its copies).
    auto command = std::make_unique<SetWeightsCommand>(doc.get(), std::vector<int>{18},
                                                       std::vector<SkinInfluences>{arm});
    QCOMPARE(command->vertices(), std::vector<int>{3});
    PUSH(std::move(command));
    const auto weights = meshprops::weights(doc->mesh());
    QVERIFY(weights[3] == arm);
    QVERIFY(weights[18] == arm);
    checkUndoRedo(*doc, a);
}

void TestCommands::setWeightsOnMeshWithoutWeights()
{
    Document doc;
    DocumentContent content;
    content.rig = makeRig();
    content.mesh = makeMesh(); // no weights property at all
    doc.resetContent(content);
    const QByteArray a = doc.fingerprint();
    PUSH(std::make_unique<SetWeightsCommand>(
        &doc, std::vector<int>{0},
        std::vector<SkinInfluences>{SkinInfluences::single(idOf(doc, "vl5"))}));
    checkUndoRedo(doc, a);
}

void TestCommands::setWeightsRefusals()
{
    auto doc = makeDocument();
    const SkinInfluences ok = SkinInfluences::single(idOf(*doc, "vl5"));
    REFUSE(*doc, std::make_unique<SetWeightsCommand>(doc.get(), std::vector<int>{99},
                                                     std::vector<SkinInfluences>{ok}));
    REFUSE(*doc, std::make_unique<SetWeightsCommand>(doc.get(), std::vector<int>{-1},
                                                     std::vector<SkinInfluences>{ok}));
    REFUSE(*doc, std::make_unique<SetWeightsCommand>(doc.get(), std::vector<int>{0, 1},
                                                     std::vector<SkinInfluences>{ok}));
    REFUSE(*doc, std::make_unique<SetWeightsCommand>(
                     doc.get(), std::vector<int>{0},
                     std::vector<SkinInfluences>{SkinInfluences::single(JointId{777})}));
    SkinInfluences half = ok;
    half.weights[0] = 0.5f; // does not add up to 1
    REFUSE(*doc, std::make_unique<SetWeightsCommand>(doc.get(), std::vector<int>{0},
                                                     std::vector<SkinInfluences>{half}));
    SkinInfluences gap;
    gap.joints[1] = idOf(*doc, "vl5");
    gap.weights[1] = 1.0f; // slot 0 empty: skinning would ignore it
    REFUSE(*doc, std::make_unique<SetWeightsCommand>(doc.get(), std::vector<int>{0},
                                                     std::vector<SkinInfluences>{gap}));
    SkinInfluences nan = ok;
    nan.weights[0] = std::numeric_limits<float>::quiet_NaN();
    QVERIFY(!SetWeightsCommand::validateInfluences(doc->rig(), nan).isEmpty());
}

void TestCommands::setWeightsStrokeMerges()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId vl5 = idOf(*doc, "vl5");
    const JointId arm = idOf(*doc, "l_arm");
    const std::pair<JointId, float> mix[] = {{vl5, 0.5f}, {arm, 0.5f}};
    // Three dabs of one stroke with overlapping vertices.
    PUSH(std::make_unique<SetWeightsCommand>(
        doc.get(), std::vector<int>{4, 5, 6},
        std::vector<SkinInfluences>(3, SkinInfluences::single(vl5)), 11));
    PUSH(std::make_unique<SetWeightsCommand>(
        doc.get(), std::vector<int>{6, 7},
        std::vector<SkinInfluences>(2, SkinInfluences::fromPairs(mix)), 11));
    PUSH(std::make_unique<SetWeightsCommand>(
        doc.get(), std::vector<int>{5, 8},
        std::vector<SkinInfluences>(2, SkinInfluences::single(arm)), 11));
    QCOMPARE(doc->undoStack()->count(), 1);
    QCOMPARE(doc->undoStack()->undoText(), QStringLiteral("Paint weights"));
    const auto weights = meshprops::weights(doc->mesh());
    QVERIFY(weights[4] == SkinInfluences::single(vl5));
    QVERIFY(weights[5] == SkinInfluences::single(arm));
    QVERIFY(weights[6] == SkinInfluences::fromPairs(mix));
    QVERIFY(weights[7] == SkinInfluences::fromPairs(mix));
    QVERIFY(weights[8] == SkinInfluences::single(arm));
    // One undo goes back to before the first dab (each vertex's first old value).
    checkUndoRedo(*doc, a);
}

void TestCommands::setWeightsDifferentStrokesDoNotMerge()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId vl5 = idOf(*doc, "vl5");
    const JointId arm = idOf(*doc, "l_arm");
    PUSH(std::make_unique<SetWeightsCommand>(
        doc.get(), std::vector<int>{4}, std::vector<SkinInfluences>{SkinInfluences::single(vl5)},
        1));
    const QByteArray afterFirst = doc->fingerprint();
    PUSH(std::make_unique<SetWeightsCommand>(
        doc.get(), std::vector<int>{4}, std::vector<SkinInfluences>{SkinInfluences::single(arm)},
        2));
    PUSH(std::make_unique<SetWeightsCommand>(
        doc.get(), std::vector<int>{5}, std::vector<SkinInfluences>{SkinInfluences::single(arm)},
        0));
    PUSH(std::make_unique<SetWeightsCommand>(
        doc.get(), std::vector<int>{6}, std::vector<SkinInfluences>{SkinInfluences::single(arm)},
        0));
    QCOMPARE(doc->undoStack()->count(), 4); // stroke id 0 never merges
    doc->undoStack()->setIndex(1);
    QVERIFY(doc->fingerprint() == afterFirst);
    doc->undoStack()->undo();
    QVERIFY(doc->fingerprint() == a);
}

// --- Pose ---

void TestCommands::setPoseClamped()
{
    auto doc = makeDocument();
    const JointId knee = idOf(*doc, "l_knee");
    DofLimits limits;
    limits.axis[0] = AxisLimit{0.0, 2.0};
    limits.axis[1] = AxisLimit{-0.5, 0.5};
    PUSH(std::make_unique<SetDofLimitsCommand>(doc.get(), knee, limits));
    const QByteArray a = doc->fingerprint();
    PUSH(std::make_unique<SetPoseCommand>(
        doc.get(), std::vector<JointPose>{{knee, Eigen::Vector3d(3.0, -1.0, 0.25)}}));
    QVERIFY(doc->rig().joint(knee)->pose == Eigen::Vector3d(2.0, -0.5, 0.25));
    checkUndoRedo(*doc, a);
    REFUSE(*doc, std::make_unique<SetPoseCommand>(
                     doc.get(), std::vector<JointPose>{{JointId{900}, Eigen::Vector3d::Zero()}}));
}

void TestCommands::setPoseUnclampedAndDragMerge()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId knee = idOf(*doc, "l_knee");
    const JointId hip = idOf(*doc, "l_hip");
    DofLimits limits;
    limits.axis[0] = AxisLimit{0.0, 1.0};
    PUSH(std::make_unique<SetDofLimitsCommand>(doc.get(), knee, limits));
    doc->history()->clear(); // the limits are the starting point of this test
    const QByteArray limited = doc->fingerprint();
    for (int step = 1; step <= 4; ++step)
        PUSH(std::make_unique<SetPoseCommand>(
            doc.get(), std::vector<JointPose>{{knee, Eigen::Vector3d(0.5 * step, 0, 0)}}, false,
            3));
    PUSH(std::make_unique<SetPoseCommand>(
        doc.get(), std::vector<JointPose>{{hip, Eigen::Vector3d(0, 0.2, 0)}}, false, 3));
    QCOMPARE(doc->undoStack()->count(), 1);
    QCOMPARE(doc->rig().joint(knee)->pose.x(), 2.0); // beyond the limit: not clamped
    QCOMPARE(doc->rig().joint(hip)->pose.y(), 0.2);
    checkUndoRedo(*doc, limited);
    QVERIFY(limited != a);
}

// --- Reference images ---

void TestCommands::addReferenceImage()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    ReferenceImage side = makeReferenceImage(0, "side.png");
    side.view = ReferenceView::Side;
    auto command = std::make_unique<AddReferenceImageCommand>(doc.get(), side);
    const std::uint32_t id = command->imageId();
    QVERIFY(id != 0 && id != 1);
    PUSH(std::move(command));
    QCOMPARE(doc->referenceImages().size(), size_t(2));
    QCOMPARE(doc->referenceImages().back().id, id);
    QCOMPARE(doc->referenceImage(id)->view, ReferenceView::Side);
    checkUndoRedo(*doc, a);

    // At a given index.
    const QByteArray b = doc->fingerprint();
    PUSH(
        std::make_unique<AddReferenceImageCommand>(doc.get(), makeReferenceImage(0, "top.png"), 0));
    QCOMPARE(doc->referenceImages().front().name, QStringLiteral("top.png"));
    checkUndoRedo(*doc, b);

    ReferenceImage broken = makeReferenceImage(0, "notes.txt");
    broken.bytes = QByteArrayLiteral("not an image");
    REFUSE(*doc, std::make_unique<AddReferenceImageCommand>(doc.get(), broken));
    REFUSE(*doc,
           std::make_unique<AddReferenceImageCommand>(doc.get(), makeReferenceImage(1, "dup.png")));
}

void TestCommands::setReferenceImage()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    ReferenceImage image = doc->referenceImages().front();
    image.centre = QPointF(0.3, 0.9);
    image.width = 1.7;
    image.opacity = 0.25;
    image.visible = false;
    image.locked = true;
    PUSH(std::make_unique<SetReferenceImageCommand>(doc.get(), image));
    QVERIFY(*doc->referenceImage(image.id) == image);
    checkUndoRedo(*doc, a);
}

void TestCommands::setReferenceImageDragMerges()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const ReferenceImage start = doc->referenceImages().front();
    ReferenceImage moving = start;
    for (int i = 1; i <= 5; ++i) {
        moving.centre = QPointF(0.1 * i, 1.0);
        PUSH(std::make_unique<SetReferenceImageCommand>(doc.get(), moving, 42));
    }
    QCOMPARE(doc->undoStack()->count(), 1);
    QCOMPARE(doc->referenceImage(start.id)->centre, QPointF(0.5, 1.0));
    checkUndoRedo(*doc, a);
    // Another drag id is another step.
    moving.opacity = 0.9;
    PUSH(std::make_unique<SetReferenceImageCommand>(doc.get(), moving, 43));
    QCOMPARE(doc->undoStack()->count(), 2);
}

void TestCommands::setReferenceImageRefusals()
{
    auto doc = makeDocument();
    ReferenceImage image = doc->referenceImages().front();
    ReferenceImage bad = image;
    bad.width = 0.0;
    REFUSE(*doc, std::make_unique<SetReferenceImageCommand>(doc.get(), bad));
    bad = image;
    bad.opacity = 1.5;
    REFUSE(*doc, std::make_unique<SetReferenceImageCommand>(doc.get(), bad));
    bad = image;
    bad.id = 55;
    REFUSE(*doc, std::make_unique<SetReferenceImageCommand>(doc.get(), bad));
    // Locked: its placement cannot change, but it can be unlocked (and faded).
    image.locked = true;
    PUSH(std::make_unique<SetReferenceImageCommand>(doc.get(), image));
    ReferenceImage moved = image;
    moved.centre = QPointF(5.0, 5.0);
    REFUSE(*doc, std::make_unique<SetReferenceImageCommand>(doc.get(), moved));
    ReferenceImage faded = image;
    faded.opacity = 0.1;
    PUSH(std::make_unique<SetReferenceImageCommand>(doc.get(), faded));
    ReferenceImage unlocked = faded;
    unlocked.locked = false;
    unlocked.centre = QPointF(5.0, 5.0);
    PUSH(std::make_unique<SetReferenceImageCommand>(doc.get(), unlocked));
    QCOMPARE(doc->referenceImage(image.id)->centre, QPointF(5.0, 5.0));
}

void TestCommands::removeReferenceImage()
{
    auto doc = makeDocument();
    PUSH(std::make_unique<AddReferenceImageCommand>(doc.get(), makeReferenceImage(0, "top.png")));
    const QByteArray a = doc->fingerprint();
    const std::uint32_t first = doc->referenceImages().front().id;
    PUSH(std::make_unique<RemoveReferenceImageCommand>(doc.get(), first));
    QVERIFY(!doc->referenceImage(first));
    QCOMPARE(doc->referenceImages().size(), size_t(1));
    checkUndoRedo(*doc, a);
    doc->undoStack()->undo();
    QCOMPARE(doc->referenceImages().front().id, first); // back in its place, not at the end
    REFUSE(*doc, std::make_unique<RemoveReferenceImageCommand>(doc.get(), 999));
}

// --- Change events ---

void TestCommands::changeEvents()
{
    auto doc = makeDocument();
    QSignalSpy spy(doc.get(), &Document::changed);
    auto lastEvent = [&spy] { return spy.takeLast().at(0).value<ChangeEvent>(); };
    const JointId knee = idOf(*doc, "l_knee");

    // A rename is a name change only: nothing that rebuilds the mesh or the hierarchy.
    PUSH(std::make_unique<RenameJointCommand>(doc.get(), knee, QStringLiteral("knee")));
    QCOMPARE(spy.count(), 1);
    ChangeEvent e = lastEvent();
    QCOMPARE(int(e.parts), int(ChangeEvent::JointNames));
    QCOMPARE(e.joints, std::vector<JointId>{knee});
    QVERIFY(!e.touchesAny(ChangeEvent::kRebindParts | ChangeEvent::Weights));

    PUSH(std::make_unique<MoveJointCommand>(doc.get(), knee, Eigen::Vector3d(0.1, 0.3, 0.0)));
    e = lastEvent();
    QCOMPARE(int(e.parts), int(ChangeEvent::RestTransforms));
    QCOMPARE(e.joints, std::vector<JointId>{knee});

    DofLimits limits;
    limits.axis[0] = AxisLimit{0.0, 1.0};
    PUSH(std::make_unique<SetDofLimitsCommand>(doc.get(), knee, limits));
    QCOMPARE(int(lastEvent().parts), int(ChangeEvent::Limits));

    PUSH(std::make_unique<SetPoseCommand>(doc.get(), std::vector<JointPose>{{knee, {0.1, 0, 0}}}));
    e = lastEvent();
    QCOMPARE(int(e.parts), int(ChangeEvent::Pose));

    PUSH(std::make_unique<SetWeightsCommand>(
        doc.get(), std::vector<int>{2, 1},
        std::vector<SkinInfluences>(2, SkinInfluences::single(knee))));
    e = lastEvent();
    QCOMPARE(int(e.parts), int(ChangeEvent::Weights));
    QCOMPARE(e.vertices, (std::vector<int>{1, 2}));

    PUSH(std::make_unique<AddJointCommand>(doc.get(), knee, Eigen::Vector3d(0, -0.4, 0)));
    e = lastEvent();
    QVERIFY(e.touches(ChangeEvent::Hierarchy));

    spy.clear();
    PUSH(std::make_unique<RemoveJointCommand>(doc.get(), knee));
    // Weights moved, the animation keys went and the rig changed: one transaction, one event.
    QCOMPARE(spy.count(), 1);
    e = spy.at(0).at(0).value<ChangeEvent>();
    QVERIFY(e.touches(ChangeEvent::Weights) && e.touches(ChangeEvent::Animation) &&
            e.touches(ChangeEvent::Hierarchy));
    spy.clear();
    doc->undoStack()->undo();
    QCOMPARE(spy.count(), 1);
    QVERIFY(spy.at(0).at(0).value<ChangeEvent>().touches(ChangeEvent::Hierarchy));

    spy.clear();
    ReferenceImage image = doc->referenceImages().front();
    image.opacity = 0.8;
    PUSH(std::make_unique<SetReferenceImageCommand>(doc.get(), image));
    QCOMPARE(int(lastEvent().parts), int(ChangeEvent::ReferenceImages));

    PUSH(std::make_unique<ImportMeshCommand>(doc.get(), makeMesh(), std::vector<MeshGroup>{},
                                             std::vector<Material>{}, QStringLiteral("m.obj")));
    e = lastEvent();
    QVERIFY(e.touches(ChangeEvent::MeshTopology) && e.touches(ChangeEvent::Weights) &&
            e.touches(ChangeEvent::Materials));
    QVERIFY(!e.touches(ChangeEvent::Hierarchy));

    // A refused command emits nothing.
    spy.clear();
    REFUSE(*doc, std::make_unique<RenameJointCommand>(doc.get(), idOf(*doc, "vl5"), QString()));
    QCOMPARE(spy.count(), 0);
}

void TestCommands::obsoleteCommandPushedDirectly()
{
    // Running a refused command directly must not change the document either.
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    RenameJointCommand direct(doc.get(), idOf(*doc, "vl5"), QString());
    direct.redo();
    direct.undo();
    QVERIFY(doc->fingerprint() == a);
}

void TestCommands::pushCommandKeepsRedoHistoryOnRefusal()
{
    auto doc = makeDocument();
    PUSH(std::make_unique<RenameJointCommand>(doc.get(), idOf(*doc, "vl5"),
                                              QStringLiteral("spine")));
    doc->undoStack()->undo();
    QVERIFY(doc->undoStack()->canRedo());
    QVERIFY(!pushCommand(std::make_unique<RenameJointCommand>(doc.get(), idOf(*doc, "vl5"),
                                                              QStringLiteral("l_knee"))));
    QVERIFY(doc->undoStack()->canRedo());
}

QTEST_GUILESS_MAIN(TestCommands)
#include "tst_commands.moc"
