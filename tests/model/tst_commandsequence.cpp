// A long seeded random sequence of commands of every kind on one document: undoing everything
// gives back the initial document exactly, redoing everything the final one, and every
// intermediate state is reproduced on the way (fingerprints compare the whole document).
#include "commandtestfixture.h"

#include "model/commands/addjointcommand.h"
#include "model/commands/addreferenceimagecommand.h"
#include "model/commands/applyhanimtemplatecommand.h"
#include "model/commands/importmeshcommand.h"
#include "model/commands/jointmirror.h"
#include "model/commands/movejointcommand.h"
#include "model/commands/placeatorigincommand.h"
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

#include <QSet>
#include <QStringList>
#include <QTest>
#include <QUndoStack>

#include <memory>
#include <random>

using namespace marionette;
using namespace marionette::testing;

class TestCommandSequence : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void randomSequenceUndoesAndRedoesExactly_data();
    void randomSequenceUndoesAndRedoesExactly();
};

namespace {

class RandomEditor
{
public:
    RandomEditor(Document *doc, unsigned seed) : m_doc(doc), m_rng(seed) {}

    /// A random command of a random kind (some of them refused: those are part of the test too).
    std::unique_ptr<DocumentCommand> next()
    {
        const Rig &rig = m_doc->rig();
        switch (pick(15)) {
        case 0:
            return std::make_unique<AddJointCommand>(m_doc, anyJointOrRoot(), vector(0.3),
                                                     QStringLiteral("j"));
        case 1:
            return AddJointCommand::atWorldPosition(m_doc, anyJointOrRoot(), vector(1.0));
        case 2:
            if (rig.jointCount() < 4)
                return nullptr;
            return std::make_unique<RemoveJointCommand>(m_doc, anyJoint());
        case 3:
            return std::make_unique<RenameJointCommand>(m_doc, anyJoint(),
                                                        QStringLiteral("n%1").arg(pick(40)));
        case 4:
            return std::make_unique<ReparentJointCommand>(m_doc, anyJoint(), anyJointOrRoot());
        case 5: {
            const JointId joint = anyJoint();
            const auto mode = pick(2) ? MoveJointCommand::Mode::ChildrenStay
                                      : MoveJointCommand::Mode::ChildrenFollow;
            if (pick(2))
                return std::make_unique<MoveJointCommand>(
                    m_doc, mirroredJointMoves(rig, joint, vector(1.0)), mode);
            return std::make_unique<MoveJointCommand>(m_doc, joint, vector(1.0), mode, pick(3));
        }
        case 6:
            return std::make_unique<SetRestRotationCommand>(m_doc, anyJoint(), vector(3.0));
        case 7: {
            std::array<SetDofLimitsCommand::AxisDegrees, 3> axes{};
            for (auto &a : axes)
                a = {uniform(-200.0, 50.0), uniform(-50.0, 200.0)}; // sometimes min > max
            return SetDofLimitsCommand::fromDegrees(m_doc, anyJoint(), axes);
        }
        case 8: {
            const JointId id = anyJoint();
            RigJoint joint = rig.joint(id) ? *rig.joint(id) : RigJoint{};
            joint.id = id;
            joint.type = static_cast<JointType>(pick(3));
            joint.axis = vector(1.0);
            joint.comment = QStringLiteral("c%1").arg(pick(5));
            joint.hasColor = pick(2);
            joint.color = {float(uniform(0, 1)), 0.5f, 0.25f};
            return std::make_unique<SetJointPropertiesCommand>(m_doc, joint);
        }
        case 9:
        case 10: {
            std::vector<int> vertices;
            std::vector<SkinInfluences> weights;
            const int n = 1 + pick(6);
            for (int i = 0; i < n; ++i) {
                vertices.push_back(pick(int(m_doc->mesh().n_vertices())));
                std::vector<std::pair<JointId, float>> pairs;
                for (int k = pick(4); k > 0; --k)
                    pairs.emplace_back(anyJoint(), float(uniform(0.05, 1.0)));
                weights.push_back(SkinInfluences::fromPairs(pairs));
            }
            return std::make_unique<SetWeightsCommand>(m_doc, vertices, weights, pick(3));
        }
        case 11:
            return std::make_unique<SetPoseCommand>(
                m_doc, std::vector<JointPose>{{anyJoint(), vector(2.0)}, {anyJoint(), vector(2.0)}},
                pick(2) == 0, pick(3));
        case 12:
            return std::make_unique<AddReferenceImageCommand>(m_doc, makeReferenceImage(0, "r.png"),
                                                              pick(3) - 1);
        case 13: {
            if (m_doc->referenceImages().empty())
                return nullptr;
            ReferenceImage image = anyImage();
            image.centre = QPointF(uniform(-1, 1), uniform(-1, 1));
            image.opacity = uniform(0, 1);
            image.locked = pick(4) == 0;
            image.visible = pick(2);
            return std::make_unique<SetReferenceImageCommand>(m_doc, image, pick(3));
        }
        default:
            if (pick(12) == 0)
                return std::make_unique<ApplyHanimTemplateCommand>(m_doc, QStringLiteral("loa1"),
                                                                   false);
            if (pick(12) == 0)
                return PlaceAtOriginCommand::create(m_doc);
            if (pick(3) == 0)
                return std::make_unique<ImportMeshCommand>(
                    m_doc, makeMesh(float(uniform(-1, 1))), std::vector<MeshGroup>{},
                    std::vector<Material>{}, QStringLiteral("m.obj"));
            if (m_doc->referenceImages().empty())
                return nullptr;
            return std::make_unique<RemoveReferenceImageCommand>(m_doc, anyImage().id);
        }
    }

private:
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(m_rng); }
    double uniform(double a, double b)
    {
        return std::uniform_real_distribution<double>(a, b)(m_rng);
    }
    Eigen::Vector3d vector(double r) { return {uniform(-r, r), uniform(-r, r), uniform(-r, r)}; }
    JointId anyJoint()
    {
        const Rig &rig = m_doc->rig();
        if (rig.isEmpty() || pick(30) == 0)
            return JointId{9999}; // a missing joint now and then
        return rig.joints()[pick(rig.jointCount())].id;
    }
    JointId anyJointOrRoot() { return pick(8) == 0 ? JointId{} : anyJoint(); }
    ReferenceImage anyImage()
    {
        const auto &images = m_doc->referenceImages();
        return images[pick(int(images.size()))];
    }

    Document *m_doc;
    std::mt19937 m_rng;
};

} // namespace

void TestCommandSequence::randomSequenceUndoesAndRedoesExactly_data()
{
    QTest::addColumn<unsigned>("seed");
    QTest::newRow("seed 1") << 1u;
    QTest::newRow("seed 20240613") << 20240613u;
    QTest::newRow("seed 777") << 777u;
}

void TestCommandSequence::randomSequenceUndoesAndRedoesExactly()
{
    QFETCH(unsigned, seed);
    Document doc;
    doc.resetContent(makeContent());
    RandomEditor editor(&doc, seed);
    QUndoStack *stack = doc.undoStack();

    // states[i] is the document after the first i steps of the stack (merges fold steps).
    std::vector<QByteArray> states{doc.fingerprint()};
    int pushed = 0;
    int refused = 0;
    for (int i = 0; i < 600; ++i) {
        std::unique_ptr<DocumentCommand> command = editor.next();
        if (!command)
            continue;
        const bool wasRefused = command->isRefused();
        const QByteArray before = doc.fingerprint();
        if (!pushCommand(std::move(command))) {
            refused += wasRefused;
            QVERIFY(doc.fingerprint() == before);
            continue;
        }
        ++pushed;
        states.resize(stack->index()); // a merge replaced the last step
        states.push_back(doc.fingerprint());
        QCOMPARE(int(states.size()), stack->index() + 1);
        // The rig stays a valid kinematic skeleton whatever the sequence did.
        QString error;
        QVERIFY2(doc.rig().buildSkeleton(&error).has_value(), qPrintable(error));
    }
    QVERIFY(pushed > 300);
    QVERIFY(refused > 10);
    QVERIFY(stack->count() > 100);
    // Every kind of command made it onto the stack (their texts start differently).
    QSet<QString> kinds;
    for (int i = 0; i < stack->count(); ++i)
        kinds.insert(stack->text(i).section(QLatin1Char(' '), 0, 1));
    QVERIFY2(kinds.size() >= 16, qPrintable(QStringList(kinds.begin(), kinds.end()).join(u", ")));

    for (int i = stack->index(); i > 0; --i) {
        stack->undo();
        QVERIFY2(doc.fingerprint() == states[i - 1],
                 qPrintable(QStringLiteral("undo to step %1").arg(i - 1)));
    }
    QVERIFY(doc.fingerprint() == states.front());
    for (int i = 1; i <= stack->count(); ++i) {
        stack->redo();
        QVERIFY2(doc.fingerprint() == states[i],
                 qPrintable(QStringLiteral("redo to step %1").arg(i)));
    }
    QVERIFY(doc.fingerprint() == states.back());
}

QTEST_GUILESS_MAIN(TestCommandSequence)
#include "tst_commandsequence.moc"
