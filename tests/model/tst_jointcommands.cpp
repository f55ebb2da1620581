// The joint commands (add, remove, rename, reparent, move, rest rotation, limits, properties)
// and the mirror helpers: redo -> undo -> redo compares the whole document
// (Document::fingerprint), plus the specific change each makes and its refusals.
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

#include "kinematics/rotation.h"

#include <QTest>
#include <QUndoStack>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

using namespace marionette;
using namespace marionette::testing;

class TestJointCommands : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void addJointWithOffset();
    void addJointAtWorldPosition();
    void addJointNamesAreUniqueAndIdsStable();
    void addJointRefusals();
    void removeJoint();
    void removeRootJoint();
    void removeMissingJointIsRefused();
    void renameJoint();
    void renameRefusals_data();
    void renameRefusals();
    void renameToSameNameIsNoOp();
    void reparentJointKeepsWorldTransforms();
    void reparentToRoot();
    void reparentRefusals();
    void moveJointChildrenFollow();
    void moveJointChildrenStay();
    void moveSeveralJointsMirrored();
    void moveParentAndChildTogether();
    void moveJointNudgesMerge();
    void moveJointRefusals();
    void setRestRotation();
    void setDofLimits();
    void setDofLimitsFromDegrees();
    void dofLimitRefusals_data();
    void dofLimitRefusals();
    void setJointProperties();
    void setJointPropertiesRefusals();
    void mirrorHelpers();
};

// --- AddJoint ---

void TestJointCommands::addJointWithOffset()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId vl5 = idOf(*doc, "vl5");
    const Eigen::Vector3d offset(0.05, 0.1, -0.02);
    auto command =
        std::make_unique<AddJointCommand>(doc.get(), vl5, offset, QStringLiteral("neck"));
    const JointId id = command->jointId();
    PUSH(std::move(command));
    const RigJoint *added = doc->rig().joint(id);
    QVERIFY(added);
    QCOMPARE(added->name, QStringLiteral("neck"));
    QCOMPARE(added->parent, vl5);
    VERIFY_NEAR(added->offset, offset);
    // World pivot = W(vl5) · offset.
    const Eigen::Matrix4d parent = worldMatrix(*doc, vl5);
    VERIFY_NEAR(worldPosition(*doc, id),
                (parent.topLeftCorner<3, 3>() * offset + parent.topRightCorner<3, 1>()).eval());
    QCOMPARE(doc->rig().jointCount(), makeRig().jointCount() + 1);
    checkUndoRedo(*doc, a);
}

void TestJointCommands::addJointAtWorldPosition()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId vl5 = idOf(*doc, "vl5"); // under two rotated joints: a real frame change
    const Eigen::Vector3d target(0.3, 1.9, 0.2);
    auto command = AddJointCommand::atWorldPosition(doc.get(), vl5, target, QStringLiteral("hand"));
    const JointId id = command->jointId();
    PUSH(std::move(command));
    VERIFY_NEAR(worldPosition(*doc, id), target);
    checkUndoRedo(*doc, a);

    // A new root at a world position: offset = position.
    const QByteArray b = doc->fingerprint();
    auto root = AddJointCommand::atWorldPosition(doc.get(), {}, target);
    const JointId rootId = root->jointId();
    PUSH(std::move(root));
    QVERIFY(!doc->rig().joint(rootId)->parent.isValid());
    VERIFY_NEAR(worldPosition(*doc, rootId), target);
    checkUndoRedo(*doc, b);
}

void TestJointCommands::addJointNamesAreUniqueAndIdsStable()
{
    auto doc = makeDocument();
    const JointId root = idOf(*doc, "humanoid_root");
    auto first = std::make_unique<AddJointCommand>(doc.get(), root, Eigen::Vector3d(0, 1, 0));
    const JointId firstId = first->jointId();
    PUSH(std::move(first));
    auto second = std::make_unique<AddJointCommand>(doc.get(), root, Eigen::Vector3d(0, 2, 0));
    const JointId secondId = second->jointId();
    PUSH(std::move(second));
    auto third = std::make_unique<AddJointCommand>(doc.get(), root, Eigen::Vector3d(0, 3, 0),
                                                   QStringLiteral("l_hip"));
    const JointId thirdId = third->jointId();
    PUSH(std::move(third));
    QCOMPARE(doc->rig().joint(firstId)->name, QStringLiteral("joint"));
    QCOMPARE(doc->rig().joint(secondId)->name, QStringLiteral("joint.1"));
    QCOMPARE(doc->rig().joint(thirdId)->name, QStringLiteral("l_hip.1"));
    QVERIFY(firstId != secondId && secondId != thirdId);
    // Ids are fixed at construction: a later command referring to the joint survives undo/redo.
    PUSH(std::make_unique<RenameJointCommand>(doc.get(), secondId, QStringLiteral("spare")));
    doc->undoStack()->setIndex(0);
    QVERIFY(!doc->rig().joint(secondId));
    doc->undoStack()->setIndex(doc->undoStack()->count());
    QCOMPARE(doc->rig().joint(secondId)->name, QStringLiteral("spare"));

    // A full RigJoint keeps its fields; its id is replaced by a fresh one.
    RigJoint prototype = makeJoint(root, "l_hip", {0.2, 0.0, 0.0});
    prototype.id = idOf(*doc, "l_hip");
    prototype.type = JointType::Hinge;
    prototype.hanimName = QStringLiteral("l_shoulder");
    auto full = std::make_unique<AddJointCommand>(doc.get(), prototype);
    const JointId fullId = full->jointId();
    PUSH(std::move(full));
    QVERIFY(fullId != prototype.id);
    QCOMPARE(doc->rig().joint(fullId)->type, JointType::Hinge);
    QCOMPARE(doc->rig().joint(fullId)->hanimName, QStringLiteral("l_shoulder"));
    QCOMPARE(doc->rig().joint(fullId)->name, QStringLiteral("l_hip.2"));
}

void TestJointCommands::addJointRefusals()
{
    auto doc = makeDocument();
    REFUSE(*doc,
           std::make_unique<AddJointCommand>(doc.get(), JointId{999}, Eigen::Vector3d(0, 0, 0)));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    REFUSE(*doc, std::make_unique<AddJointCommand>(doc.get(), idOf(*doc, "vl5"),
                                                   Eigen::Vector3d(nan, 0, 0)));
    REFUSE(*doc, std::make_unique<AddJointCommand>(doc.get(), JointId{}, Eigen::Vector3d(0, 0, 0),
                                                   QString(40, QLatin1Char('x'))));
}

// --- RemoveJoint ---

void TestJointCommands::removeJoint()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId sacro = idOf(*doc, "sacroiliac");
    const JointId root = idOf(*doc, "humanoid_root");
    const JointId vl5 = idOf(*doc, "vl5");
    const JointId skull = idOf(*doc, "skullbase");
    const Eigen::Matrix4d vl5World = worldMatrix(*doc, vl5);
    const Eigen::Vector3d skullWorld = worldPosition(*doc, skull);
    const std::vector<SkinInfluences> oldWeights(meshprops::weights(doc->mesh()).begin(),
                                                 meshprops::weights(doc->mesh()).end());

    PUSH(std::make_unique<RemoveJointCommand>(doc.get(), sacro));
    QVERIFY(!doc->rig().joint(sacro));
    QCOMPARE(doc->rig().joint(vl5)->parent, root);
    // The child (a rotated joint under a rotated joint) keeps its whole rest world transform.
    QVERIFY((worldMatrix(*doc, vl5) - vl5World).cwiseAbs().maxCoeff() < 1e-12);
    VERIFY_NEAR(worldPosition(*doc, skull), skullWorld);
    // The removed joint's weight went to its parent; nothing refers to it any more.
    const auto weights = meshprops::weights(doc->mesh());
    bool sawMoved = false;
    for (size_t v = 0; v < weights.size(); ++v) {
        QCOMPARE(weights[v].weightOf(sacro), 0.0f);
        const float expected = oldWeights[v].weightOf(root) + oldWeights[v].weightOf(sacro);
        // Whole percents (the MS3D form) after the move: within half a percent.
        QVERIFY(std::abs(weights[v].weightOf(root) - expected) <= 0.005f + 1e-6f);
        QVERIFY(weights[v].isQuantisedToPercent());
        sawMoved = sawMoved || oldWeights[v].weightOf(sacro) > 0.0f;
    }
    QVERIFY(sawMoved);
    checkUndoRedo(*doc, a);
}

void TestJointCommands::removeRootJoint()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId root = idOf(*doc, "humanoid_root");
    const JointId lHip = idOf(*doc, "l_hip");
    const JointId lKnee = idOf(*doc, "l_knee");
    const Eigen::Vector3d hipWorld = worldPosition(*doc, lHip);
    QVERIFY(doc->content().animation.keys.contains(root));

    PUSH(std::make_unique<RemoveJointCommand>(doc.get(), root));
    QVERIFY(!doc->rig().joint(lHip)->parent.isValid());
    VERIFY_NEAR(worldPosition(*doc, lHip), hipWorld);
    QVERIFY(!doc->content().animation.keys.contains(root));
    QVERIFY(doc->content().animation.keys.contains(lKnee));
    // Rows 4-5 had root 0.6 + sacroiliac 0.4: the root's share is dropped, the rest renormalised.
    const SkinInfluences w = meshprops::weights(doc->mesh())[8];
    QCOMPARE(w.count(), 1);
    QCOMPARE(w.weightOf(idOf(*doc, "sacroiliac")), 1.0f);
    checkUndoRedo(*doc, a);
    doc->undoStack()->undo();
    QVERIFY(doc->content().animation.keys.contains(root));
}

void TestJointCommands::removeMissingJointIsRefused()
{
    auto doc = makeDocument();
    REFUSE(*doc, std::make_unique<RemoveJointCommand>(doc.get(), JointId{4242}));
    REFUSE(*doc, std::make_unique<RemoveJointCommand>(doc.get(), JointId{}));
}

// --- RenameJoint ---

void TestJointCommands::renameJoint()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId knee = idOf(*doc, "l_knee");
    const QString longest(RenameJointCommand::kMaxNameLength, QLatin1Char('k'));
    QVERIFY(RenameJointCommand::validateName(doc->rig(), longest, knee).isEmpty());
    PUSH(std::make_unique<RenameJointCommand>(doc.get(), knee, QStringLiteral("Knie_é")));
    QCOMPARE(doc->rig().joint(knee)->name, QStringLiteral("Knie_é"));
    QCOMPARE(doc->rig().joint(knee)->hanimName, QStringLiteral("l_knee"));
    QCOMPARE(doc->undoStack()->undoText(), QStringLiteral("Rename joint l_knee to Knie_é"));
    checkUndoRedo(*doc, a);
}

void TestJointCommands::renameRefusals_data()
{
    QTest::addColumn<QString>("name");
    QTest::newRow("existing") << QStringLiteral("r_knee");
    QTest::newRow("empty") << QString();
    QTest::newRow("blank") << QStringLiteral("   ");
    QTest::newRow("32 characters") << QString(32, QLatin1Char('a'));
    QTest::newRow("not Latin-1") << QStringLiteral("колено");
    QTest::newRow("control character") << QStringLiteral("knee\tleft");
}

void TestJointCommands::renameRefusals()
{
    QFETCH(QString, name);
    auto doc = makeDocument();
    const JointId knee = idOf(*doc, "l_knee");
    QVERIFY(!RenameJointCommand::validateName(doc->rig(), name, knee).isEmpty());
    auto command = std::make_unique<RenameJointCommand>(doc.get(), knee, name);
    QVERIFY(command->isRefused());
    QCOMPARE(command->errorString(), RenameJointCommand::validateName(doc->rig(), name, knee));
    REFUSE(*doc, std::move(command));
}

void TestJointCommands::renameToSameNameIsNoOp()
{
    auto doc = makeDocument();
    const JointId knee = idOf(*doc, "l_knee");
    QString error = QStringLiteral("stale");
    QVERIFY(!pushCommand(
        std::make_unique<RenameJointCommand>(doc.get(), knee, QStringLiteral("l_knee")), &error));
    QVERIFY(error.isEmpty()); // nothing to do is not an error
    QCOMPARE(doc->undoStack()->count(), 0);
    REFUSE(*doc, std::make_unique<RenameJointCommand>(doc.get(), JointId{77}, QStringLiteral("x")));
}

// --- ReparentJoint ---

void TestJointCommands::reparentJointKeepsWorldTransforms()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId lHip = idOf(*doc, "l_hip");
    const JointId lKnee = idOf(*doc, "l_knee");
    const JointId vl5 = idOf(*doc, "vl5"); // rotated frame: offsets and rest rotation must change
    const Eigen::Matrix4d hipWorld = worldMatrix(*doc, lHip);
    const Eigen::Matrix4d kneeWorld = worldMatrix(*doc, lKnee);
    const Eigen::Vector3d oldOffset = doc->rig().joint(lHip)->offset;

    PUSH(std::make_unique<ReparentJointCommand>(doc.get(), lHip, vl5));
    QCOMPARE(doc->rig().joint(lHip)->parent, vl5);
    QVERIFY(!near(doc->rig().joint(lHip)->offset, oldOffset, 1e-3));
    QVERIFY((worldMatrix(*doc, lHip) - hipWorld).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY((worldMatrix(*doc, lKnee) - kneeWorld).cwiseAbs().maxCoeff() < 1e-12);
    // Parents still come before children in the array.
    QVERIFY(doc->rig().indexOf(vl5) < doc->rig().indexOf(lHip));
    QVERIFY(doc->rig().indexOf(lHip) < doc->rig().indexOf(lKnee));
    checkUndoRedo(*doc, a);

    // Under a joint that comes later in the array: the subtree is re-sorted after it.
    const QByteArray b = doc->fingerprint();
    const JointId sacro = idOf(*doc, "sacroiliac");
    const JointId rKnee = idOf(*doc, "r_knee");
    std::vector<std::pair<JointId, Eigen::Matrix4d>> subtree;
    for (JointId id : doc->rig().subtree(sacro))
        subtree.emplace_back(id, worldMatrix(*doc, id));
    QCOMPARE(subtree.size(), size_t(7));
    QVERIFY(doc->rig().indexOf(sacro) < doc->rig().indexOf(rKnee));
    PUSH(std::make_unique<ReparentJointCommand>(doc.get(), sacro, rKnee));
    for (const auto &[id, world] : subtree) {
        QVERIFY((worldMatrix(*doc, id) - world).cwiseAbs().maxCoeff() < 1e-12);
        QVERIFY(doc->rig().indexOf(doc->rig().joint(id)->parent) < doc->rig().indexOf(id));
    }
    checkUndoRedo(*doc, b);
}

void TestJointCommands::reparentToRoot()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId vl5 = idOf(*doc, "vl5");
    const JointId skull = idOf(*doc, "skullbase");
    const Eigen::Matrix4d world = worldMatrix(*doc, vl5);
    const Eigen::Vector3d skullWorld = worldPosition(*doc, skull);
    PUSH(std::make_unique<ReparentJointCommand>(doc.get(), vl5, JointId{}));
    QVERIFY(!doc->rig().joint(vl5)->parent.isValid());
    QVERIFY((worldMatrix(*doc, vl5) - world).cwiseAbs().maxCoeff() < 1e-12);
    VERIFY_NEAR(worldPosition(*doc, skull), skullWorld);
    checkUndoRedo(*doc, a);
}

void TestJointCommands::reparentRefusals()
{
    auto doc = makeDocument();
    const JointId sacro = idOf(*doc, "sacroiliac");
    const JointId skull = idOf(*doc, "skullbase");
    QVERIFY(!ReparentJointCommand::validate(doc->rig(), sacro, skull).isEmpty());
    REFUSE(*doc, std::make_unique<ReparentJointCommand>(doc.get(), sacro, skull)); // own subtree
    REFUSE(*doc, std::make_unique<ReparentJointCommand>(doc.get(), sacro, sacro)); // itself
    REFUSE(*doc, std::make_unique<ReparentJointCommand>(doc.get(), JointId{99}, sacro));
    REFUSE(*doc, std::make_unique<ReparentJointCommand>(doc.get(), sacro, JointId{99}));
    QVERIFY(ReparentJointCommand::validate(doc->rig(), skull, sacro).isEmpty());
}

// --- MoveJoint ---

void TestJointCommands::moveJointChildrenFollow()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId sacro = idOf(*doc, "sacroiliac");
    const JointId vl5 = idOf(*doc, "vl5");
    const JointId skull = idOf(*doc, "skullbase");
    const Eigen::Vector3d old = worldPosition(*doc, sacro);
    const Eigen::Vector3d target(0.05, 1.2, 0.1);
    const Eigen::Vector3d vl5Offset = doc->rig().joint(vl5)->offset;
    const Eigen::Vector3d skullWorld = worldPosition(*doc, skull);
    const Eigen::Vector3d lHipWorld = worldPosition(*doc, idOf(*doc, "l_hip"));

    PUSH(std::make_unique<MoveJointCommand>(doc.get(), sacro, target));
    VERIFY_NEAR(worldPosition(*doc, sacro), target);
    QVERIFY(doc->rig().joint(vl5)->offset == vl5Offset);
    // The subtree moved rigidly by the pivot's displacement (rotations do not change).
    VERIFY_NEAR(worldPosition(*doc, skull), (skullWorld + (target - old)).eval());
    VERIFY_NEAR(worldPosition(*doc, idOf(*doc, "l_hip")), lHipWorld); // not below: untouched
    checkUndoRedo(*doc, a);
}

void TestJointCommands::moveJointChildrenStay()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId vl5 = idOf(*doc, "vl5");
    const std::vector<JointId> children = doc->rig().children(vl5);
    QCOMPARE(children.size(), size_t(3));
    std::vector<Eigen::Vector3d> childWorld;
    for (JointId c : children)
        childWorld.push_back(worldPosition(*doc, c));
    const Eigen::Vector3d target(-0.1, 1.5, 0.2);

    PUSH(std::make_unique<MoveJointCommand>(doc.get(), vl5, target,
                                            MoveJointCommand::Mode::ChildrenStay));
    VERIFY_NEAR(worldPosition(*doc, vl5), target);
    for (size_t i = 0; i < children.size(); ++i)
        VERIFY_NEAR(worldPosition(*doc, children[i]), childWorld[i]);
    checkUndoRedo(*doc, a);
}

void TestJointCommands::moveSeveralJointsMirrored()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId lHip = idOf(*doc, "l_hip");
    const JointId rHip = idOf(*doc, "r_hip");
    const Eigen::Vector3d target(0.15, 0.9, 0.03);
    const std::vector<JointMove> moves = mirroredJointMoves(doc->rig(), lHip, target);
    QCOMPARE(moves.size(), size_t(2));
    PUSH(std::make_unique<MoveJointCommand>(doc.get(), moves,
                                            MoveJointCommand::Mode::ChildrenFollow));
    VERIFY_NEAR(worldPosition(*doc, lHip), target);
    VERIFY_NEAR(worldPosition(*doc, rHip), Eigen::Vector3d(-0.15, 0.9, 0.03));
    QCOMPARE(doc->undoStack()->undoText(), QStringLiteral("Move 2 joints"));
    checkUndoRedo(*doc, a);
}

void TestJointCommands::moveParentAndChildTogether()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId sacro = idOf(*doc, "sacroiliac");
    const JointId vl5 = idOf(*doc, "vl5");
    const JointId skull = idOf(*doc, "skullbase");
    const Eigen::Vector3d skullWorld = worldPosition(*doc, skull);
    const Eigen::Vector3d sacroTarget(0.0, 1.3, 0.0);
    const Eigen::Vector3d vl5Target(0.1, 1.6, 0.0);
    // Child listed first: the result must not depend on the order of the list.
    PUSH(std::make_unique<MoveJointCommand>(
        doc.get(), std::vector<JointMove>{{vl5, vl5Target}, {sacro, sacroTarget}},
        MoveJointCommand::Mode::ChildrenStay));
    VERIFY_NEAR(worldPosition(*doc, sacro), sacroTarget);
    VERIFY_NEAR(worldPosition(*doc, vl5), vl5Target);
    VERIFY_NEAR(worldPosition(*doc, skull), skullWorld);
    checkUndoRedo(*doc, a);
}

void TestJointCommands::moveJointNudgesMerge()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId knee = idOf(*doc, "l_knee");
    const Eigen::Vector3d start = worldPosition(*doc, knee);
    const Eigen::Vector3d step(0.01, 0.0, 0.0);
    for (int i = 1; i <= 3; ++i)
        PUSH(std::make_unique<MoveJointCommand>(doc.get(), knee, (start + i * step).eval(),
                                                MoveJointCommand::Mode::ChildrenFollow, 7));
    QCOMPARE(doc->undoStack()->count(), 1);
    VERIFY_NEAR(worldPosition(*doc, knee), (start + 3 * step).eval());
    checkUndoRedo(*doc, a);
    // A move without a merge key is its own step.
    PUSH(std::make_unique<MoveJointCommand>(doc.get(), knee, start));
    QCOMPARE(doc->undoStack()->count(), 2);
    // Nudging back exactly to the start within one key removes the step altogether. (A root's
    // offset is its world position, so the round trip is exact; under a rotated parent it would
    // come back within rounding, and such a step is kept.)
    doc->undoStack()->setIndex(0);
    const JointId root = idOf(*doc, "humanoid_root");
    const Eigen::Vector3d rootStart = worldPosition(*doc, root);
    PUSH(std::make_unique<MoveJointCommand>(doc.get(), root, (rootStart + step).eval(),
                                            MoveJointCommand::Mode::ChildrenFollow, 8));
    PUSH(std::make_unique<MoveJointCommand>(doc.get(), root, rootStart,
                                            MoveJointCommand::Mode::ChildrenFollow, 8));
    QCOMPARE(doc->undoStack()->count(), 0);
    QVERIFY(doc->fingerprint() == a);
}

void TestJointCommands::moveJointRefusals()
{
    auto doc = makeDocument();
    const double inf = std::numeric_limits<double>::infinity();
    QVERIFY(!MoveJointCommand::validate(doc->rig(), {{JointId{500}, Eigen::Vector3d::Zero()}})
                 .isEmpty());
    REFUSE(*doc,
           std::make_unique<MoveJointCommand>(doc.get(), JointId{500}, Eigen::Vector3d::Zero()));
    REFUSE(*doc, std::make_unique<MoveJointCommand>(doc.get(), idOf(*doc, "l_knee"),
                                                    Eigen::Vector3d(0, inf, 0)));
}

// --- Rest rotation and limits ---

void TestJointCommands::setRestRotation()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId lHip = idOf(*doc, "l_hip");
    const JointId lKnee = idOf(*doc, "l_knee");
    const Eigen::Vector3d pivot = worldPosition(*doc, lHip);
    const Eigen::Vector3d rotation(0.0, 0.0, std::numbers::pi / 2);
    PUSH(std::make_unique<SetRestRotationCommand>(doc.get(), lHip, rotation));
    QVERIFY(doc->rig().joint(lHip)->restRotation == rotation);
    VERIFY_NEAR(worldPosition(*doc, lHip), pivot);
    // The knee turned with the hip: its offset is now applied in the new frame.
    const Eigen::Matrix4d parentWorld = worldMatrix(*doc, idOf(*doc, "humanoid_root"));
    const Eigen::Matrix3d hipRotation = parentWorld.topLeftCorner<3, 3>() * ballRotation(rotation);
    VERIFY_NEAR(worldPosition(*doc, lKnee),
                (pivot + hipRotation * doc->rig().joint(lKnee)->offset).eval());
    checkUndoRedo(*doc, a);
    REFUSE(*doc, std::make_unique<SetRestRotationCommand>(doc.get(), lHip,
                                                          Eigen::Vector3d(std::nan(""), 0, 0)));
}

void TestJointCommands::setDofLimits()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId knee = idOf(*doc, "l_knee");
    DofLimits limits;
    limits.axis[0] = AxisLimit{-0.1, 2.5};
    limits.axis[1] = AxisLimit{0.0, 0.0};
    limits.axis[2] = AxisLimit{-kFullTurnRad, kFullTurnRad}; // the widest accepted
    PUSH(std::make_unique<SetDofLimitsCommand>(doc.get(), knee, limits));
    QVERIFY(doc->rig().joint(knee)->limits == limits);
    checkUndoRedo(*doc, a);
}

void TestJointCommands::setDofLimitsFromDegrees()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId knee = idOf(*doc, "l_knee");
    PUSH(SetDofLimitsCommand::fromDegrees(doc.get(), knee,
                                          {{{-10.0, 150.0}, {-360.0, 360.0}, {0.0, 0.0}}}));
    const DofLimits &limits = doc->rig().joint(knee)->limits;
    QCOMPARE(limits.axis[0].min, -10.0 / 180.0 * std::numbers::pi);
    QCOMPARE(limits.axis[0].max, 150.0 / 180.0 * std::numbers::pi);
    QVERIFY(limits.axis[1].isFree());
    QCOMPARE(limits.axis[2].max, 0.0);
    checkUndoRedo(*doc, a);
}

void TestJointCommands::dofLimitRefusals_data()
{
    QTest::addColumn<int>("axis");
    QTest::addColumn<double>("minDeg");
    QTest::addColumn<double>("maxDeg");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    QTest::newRow("min > max") << 0 << 30.0 << 10.0;
    QTest::newRow("NaN min") << 1 << nan << 10.0;
    QTest::newRow("infinite max") << 2 << 0.0 << inf;
    QTest::newRow("beyond +360") << 0 << 0.0 << 360.5;
    QTest::newRow("beyond -360") << 1 << -720.0 << 0.0;
}

void TestJointCommands::dofLimitRefusals()
{
    QFETCH(int, axis);
    QFETCH(double, minDeg);
    QFETCH(double, maxDeg);
    auto doc = makeDocument();
    const QString message = SetDofLimitsCommand::validateDegrees(axis, minDeg, maxDeg);
    QVERIFY(!message.isEmpty());
    const QString axisName = QString(QLatin1Char("XYZ"[axis]));
    QVERIFY2(message.contains(axisName), qPrintable(message));
    std::array<SetDofLimitsCommand::AxisDegrees, 3> axes{};
    axes[axis] = {minDeg, maxDeg};
    auto command = SetDofLimitsCommand::fromDegrees(doc.get(), idOf(*doc, "l_knee"), axes);
    QVERIFY(command->isRefused());
    QVERIFY2(command->errorString().contains(axisName), qPrintable(command->errorString()));
    REFUSE(*doc, std::move(command));
    REFUSE(*doc, std::make_unique<SetDofLimitsCommand>(doc.get(), JointId{1234}, DofLimits{}));
}

// --- Joint properties ---

void TestJointCommands::setJointProperties()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId knee = idOf(*doc, "l_knee");
    const RigJoint before = *doc->rig().joint(knee);
    RigJoint edited = before;
    edited.hanimName = QStringLiteral("l_knee_alt");
    edited.type = JointType::Hinge;
    edited.axis = Eigen::Vector3d(0.0, 0.0, 2.0);
    edited.color = {0.1f, 0.5f, 1.0f};
    edited.hasColor = true;
    edited.comment = QStringLiteral("bends one way");
    edited.name = QStringLiteral("ignored");        // not this command's field
    edited.offset = Eigen::Vector3d(9.0, 9.0, 9.0); // not this command's field either
    PUSH(std::make_unique<SetJointPropertiesCommand>(doc.get(), edited));
    const RigJoint &after = *doc->rig().joint(knee);
    QCOMPARE(after.hanimName, edited.hanimName);
    QCOMPARE(after.type, JointType::Hinge);
    QVERIFY(after.axis == Eigen::Vector3d(0.0, 0.0, 1.0)); // normalised
    QVERIFY(after.color == edited.color);
    QVERIFY(after.hasColor);
    QCOMPARE(after.comment, edited.comment);
    QCOMPARE(after.name, before.name);
    QVERIFY(after.offset == before.offset);
    QCOMPARE(doc->undoStack()->undoText(), QStringLiteral("Edit joint l_knee"));
    checkUndoRedo(*doc, a);
}

void TestJointCommands::setJointPropertiesRefusals()
{
    auto doc = makeDocument();
    RigJoint knee = *doc->rig().joint(idOf(*doc, "l_knee"));
    RigJoint duplicateHanim = knee;
    duplicateHanim.hanimName = QStringLiteral("r_knee"); // played by r_knee already
    QVERIFY(!SetJointPropertiesCommand::validate(doc->rig(), duplicateHanim).isEmpty());
    REFUSE(*doc, std::make_unique<SetJointPropertiesCommand>(doc.get(), duplicateHanim));
    RigJoint zeroAxis = knee;
    zeroAxis.axis = Eigen::Vector3d::Zero();
    REFUSE(*doc, std::make_unique<SetJointPropertiesCommand>(doc.get(), zeroAxis));
    RigJoint badColour = knee;
    badColour.color = {0.0f, 1.5f, 0.0f};
    REFUSE(*doc, std::make_unique<SetJointPropertiesCommand>(doc.get(), badColour));
    RigJoint missing = knee;
    missing.id = JointId{321};
    REFUSE(*doc, std::make_unique<SetJointPropertiesCommand>(doc.get(), missing));
}

// --- Mirror helpers ---

void TestJointCommands::mirrorHelpers()
{
    auto doc = makeDocument();
    const Rig &rig = doc->rig();
    QCOMPARE(mirroredSideName(QStringLiteral("l_knee")), QStringLiteral("r_knee"));
    QCOMPARE(mirroredSideName(QStringLiteral("r_hip")), QStringLiteral("l_hip"));
    QVERIFY(mirroredSideName(QStringLiteral("vl5")).isEmpty());
    QVERIFY(mirroredSideName(QStringLiteral("l_")).isEmpty());
    QCOMPARE(mirrorPartner(rig, idOf(*doc, "l_knee")), idOf(*doc, "r_knee"));
    QCOMPARE(mirrorPartner(rig, idOf(*doc, "r_hip")), idOf(*doc, "l_hip"));
    QCOMPARE(mirrorPartner(rig, idOf(*doc, "l_arm")), idOf(*doc, "r_arm")); // by joint name
    QVERIFY(!mirrorPartner(rig, idOf(*doc, "vl5")).isValid());
    QVERIFY(!mirrorPartner(rig, JointId{404}).isValid());

    // By H-Anim name even when the joint names say nothing about the side.
    PUSH(std::make_unique<RenameJointCommand>(doc.get(), idOf(*doc, "r_knee"),
                                              QStringLiteral("knee B")));
    QCOMPARE(mirrorPartner(doc->rig(), idOf(*doc, "l_knee")), idOf(*doc, "knee B"));

    QVERIFY(mirroredAcrossX(Eigen::Vector3d(0.2, 1.0, -0.3)) == Eigen::Vector3d(-0.2, 1.0, -0.3));
    const std::vector<JointMove> centre =
        mirroredJointMoves(doc->rig(), idOf(*doc, "vl5"), Eigen::Vector3d(0.0, 1.5, 0.0));
    QCOMPARE(centre.size(), size_t(1));
}

QTEST_GUILESS_MAIN(TestJointCommands)
#include "tst_jointcommands.moc"
