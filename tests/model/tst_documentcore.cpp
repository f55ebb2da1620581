// The document's editing core: one transaction per action (one notification listing its parts),
// the preview API tools drag through, the interaction lock, one apply path for redo and undo,
// command batches, and the undo history's memory budget.

#include "commandtestsupport.h"

#include "model/commands/compositecommand.h"
#include "model/commands/importmeshcommand.h"
#include "model/commands/movejointcommand.h"
#include "model/commands/renamejointcommand.h"
#include "model/commands/setposecommand.h"
#include "model/commands/setweightscommand.h"
#include "model/documentpreview.h"
#include "model/meshmemory.h"
#include "model/meshproperties.h"
#include "model/undohistory.h"

#include "generatedmeshes.h"

#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

using namespace marionette;
using namespace marionette::testing;

class TestDocumentCore : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void previewRevertsExactly();
    void previewCommitIsOneCommandAndOneNotification();
    void previewLocksTheDocument();
    void undoDuringPreviewCancelsIt();
    void secondPreviewIsRefused();
    void newContentCancelsPreview();
    void redoAndUndoShareOnePath();
    void batchIsOneStep();
    void batchRollsBackWhenNotPushed();
    void historyBudgetDropsOldestSteps();
    void historyBudgetKeepsCleanStateAndRedo();
    void historyBudgetDroppingTheSavedStateLeavesModified();
    void meshMemoryEstimateGrowsWithTheMesh();
};

void TestDocumentCore::previewRevertsExactly()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId knee = idOf(*doc, "l_knee");
    {
        DocumentPreview preview(doc.get());
        QVERIFY(preview.isActive());
        RigJoint moved = *doc->rig().joint(knee);
        moved.offset += Eigen::Vector3d(0.1, 0.2, 0.3);
        preview.setJoints(std::vector<RigJoint>{moved}, ChangeEvent::RestTransforms);
        preview.setWeights(std::vector<int>{0, 1},
                           std::vector<SkinInfluences>(2, SkinInfluences::single(knee)));
        preview.setPoints(std::vector<int>{2}, std::vector<OpenMesh::Vec3f>{{9, 9, 9}});
        ReferenceImage image = doc->referenceImages().front();
        image.centre += QPointF(1, 1);
        preview.setReferenceImage(image);
        QVERIFY(doc->fingerprint() != a);
        QCOMPARE(doc->undoStack()->count(), 0);
        preview.revert();
        QVERIFY(!preview.isActive());
    }
    QVERIFY(doc->fingerprint() == a);
    QVERIFY(!doc->isModified());
    QVERIFY(!doc->isInteracting());
}

void TestDocumentCore::previewCommitIsOneCommandAndOneNotification()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId knee = idOf(*doc, "l_knee");
    const Eigen::Vector3d target = worldPosition(*doc, knee) + Eigen::Vector3d(0.05, 0, 0);
    DocumentPreview preview(doc.get());
    for (int step = 1; step <= 5; ++step) {
        const std::vector<JointMove> moves{
            {knee, worldPosition(*doc, knee) + Eigen::Vector3d(0.01, 0, 0)}};
        preview.setJoints(MoveJointCommand::movedJoints(doc->rig(), moves,
                                                        MoveJointCommand::Mode::ChildrenFollow),
                          ChangeEvent::RestTransforms);
    }
    QSignalSpy spy(doc.get(), &Document::changed);
    QString error;
    QVERIFY(preview.commit(
        [&] { return std::make_unique<MoveJointCommand>(doc.get(), knee, target); }, &error));
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QCOMPARE(spy.count(), 1); // the preview vanishing and the command landing: one change
    QCOMPARE(doc->undoStack()->count(), 1);
    VERIFY_NEAR(worldPosition(*doc, knee), target);
    QVERIFY(!doc->isInteracting());
    checkUndoRedo(*doc, a);
}

void TestDocumentCore::previewLocksTheDocument()
{
    auto doc = makeDocument();
    QSignalSpy interaction(doc.get(), &Document::interactionChanged);
    auto preview = std::make_unique<DocumentPreview>(doc.get());
    QVERIFY(doc->isInteracting());
    QCOMPARE(interaction.count(), 1);
    QString error;
    QVERIFY(!pushCommand(std::make_unique<RenameJointCommand>(doc.get(), idOf(*doc, "l_knee"),
                                                              QStringLiteral("knee")),
                         &error));
    QVERIFY(!error.isEmpty());
    QCOMPARE(doc->undoStack()->count(), 0);
    preview.reset();
    QVERIFY(!doc->isInteracting());
    QCOMPARE(interaction.count(), 2);
    PUSH(std::make_unique<RenameJointCommand>(doc.get(), idOf(*doc, "l_knee"),
                                              QStringLiteral("knee")));
}

void TestDocumentCore::undoDuringPreviewCancelsIt()
{
    auto doc = makeDocument();
    const JointId knee = idOf(*doc, "l_knee");
    PUSH(std::make_unique<RenameJointCommand>(doc.get(), knee, QStringLiteral("knee")));
    const QByteArray renamed = doc->fingerprint();
    DocumentPreview preview(doc.get());
    preview.setWeights(std::vector<int>{3},
                       std::vector<SkinInfluences>{SkinInfluences::single(knee)});
    doc->undoStack()->undo(); // e.g. the History panel clicked mid-stroke
    QVERIFY(!preview.isActive());
    QVERIFY(!doc->isInteracting());
    QCOMPARE(doc->rig().joint(knee)->name, QStringLiteral("l_knee"));
    doc->undoStack()->redo();
    QVERIFY(doc->fingerprint() == renamed); // the preview's weight is gone
    // The dead preview does nothing any more, and its commit pushes nothing.
    preview.setWeights(std::vector<int>{3},
                       std::vector<SkinInfluences>{SkinInfluences::single(knee)});
    QVERIFY(doc->fingerprint() == renamed);
    QVERIFY(!preview.commit([&] {
        return std::make_unique<RenameJointCommand>(doc.get(), knee, QStringLiteral("x"));
    }));
    QCOMPARE(doc->undoStack()->count(), 1);
}

void TestDocumentCore::secondPreviewIsRefused()
{
    auto doc = makeDocument();
    DocumentPreview first(doc.get());
    DocumentPreview second(doc.get());
    QVERIFY(first.isActive());
    QVERIFY(!second.isActive());
}

void TestDocumentCore::newContentCancelsPreview()
{
    auto doc = makeDocument();
    DocumentPreview preview(doc.get());
    preview.setPoints(std::vector<int>{0}, std::vector<OpenMesh::Vec3f>{{1, 2, 3}});
    doc->resetContent(makeContent());
    QVERIFY(!preview.isActive());
    QVERIFY(!doc->isInteracting());
    QVERIFY(doc->fingerprint() == Document::fingerprint(makeContent()));
}

void TestDocumentCore::redoAndUndoShareOnePath()
{
    // Swap style: running a command's redo twice in a row (without undo) must undo it, which
    // shows there is only one apply path. (QUndoStack never does this; the test does.)
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    const JointId knee = idOf(*doc, "l_knee");
    SetWeightsCommand weights(doc.get(), std::vector<int>{0, 5},
                              std::vector<SkinInfluences>(2, SkinInfluences::single(knee)));
    weights.redo();
    const QByteArray b = doc->fingerprint();
    QVERIFY(a != b);
    weights.redo();
    QVERIFY(doc->fingerprint() == a);
    weights.undo();
    QVERIFY(doc->fingerprint() == b);
    weights.undo();
    QVERIFY(doc->fingerprint() == a);
}

void TestDocumentCore::batchIsOneStep()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    QSignalSpy spy(doc.get(), &Document::changed);
    {
        CommandBatch batch(doc.get(), QStringLiteral("two renames"));
        QVERIFY(batch.add(std::make_unique<RenameJointCommand>(doc.get(), idOf(*doc, "l_knee"),
                                                               QStringLiteral("a"))));
        // Built after the first ran: it sees the first one's result.
        QVERIFY(!batch.add(std::make_unique<RenameJointCommand>(doc.get(), idOf(*doc, "r_knee"),
                                                                QStringLiteral("a"))));
        QVERIFY(batch.add(std::make_unique<RenameJointCommand>(doc.get(), idOf(*doc, "r_knee"),
                                                               QStringLiteral("b"))));
        QCOMPARE(spy.count(), 0); // nothing is announced until the batch lands
        QVERIFY(batch.push());
    }
    QCOMPARE(spy.count(), 1);
    QCOMPARE(doc->undoStack()->count(), 1);
    QCOMPARE(doc->undoStack()->text(0), QStringLiteral("two renames"));
    checkUndoRedo(*doc, a);
}

void TestDocumentCore::batchRollsBackWhenNotPushed()
{
    auto doc = makeDocument();
    const QByteArray a = doc->fingerprint();
    {
        CommandBatch batch(doc.get(), QStringLiteral("abandoned"));
        QVERIFY(batch.add(std::make_unique<RenameJointCommand>(doc.get(), idOf(*doc, "l_knee"),
                                                               QStringLiteral("a"))));
        QVERIFY(doc->fingerprint() != a);
    }
    QVERIFY(doc->fingerprint() == a);
    QCOMPARE(doc->undoStack()->count(), 0);
}

namespace {

Mesh bigMesh()
{
    return testmeshes::gridMesh(200, 100,
                                [](double u, double v) { return Eigen::Vector3d(u, v, 0.0); });
}

/// Pushes `n` weight edits of `vertices` vertices each (a few KiB per step).
void pushWeightSteps(Document &doc, int n, int vertices)
{
    const int count = static_cast<int>(doc.mesh().n_vertices());
    const JointId knee = idOf(doc, "l_knee");
    const JointId hip = idOf(doc, "l_hip");
    for (int i = 0; i < n; ++i) {
        std::vector<int> list;
        for (int v = 0; v < std::min(vertices, count); ++v)
            list.push_back(v);
        pushCommand(std::make_unique<SetWeightsCommand>(
            &doc, list,
            std::vector<SkinInfluences>(list.size(), SkinInfluences::single(i % 2 ? knee : hip))));
    }
}

} // namespace

void TestDocumentCore::historyBudgetDropsOldestSteps()
{
    auto doc = makeDocument();
    UndoHistory *history = doc->history();
    QSignalSpy dropped(history, &UndoHistory::stepsDropped);
    PUSH(std::make_unique<ImportMeshCommand>(doc.get(), bigMesh(), std::vector<MeshGroup>{},
                                             std::vector<Material>{}, QStringLiteral("big.obj")));
    pushWeightSteps(*doc, 10, 20000);
    QCOMPARE(doc->undoStack()->count(), 11);
    const QString lastText = doc->undoStack()->text(10);
    const std::size_t perStep = history->memoryUsage() / 10; // the ten weight steps dominate
    const QByteArray now = doc->fingerprint();
    history->setBudget(perStep * 4);
    QVERIFY(history->memoryUsage() <= history->budget());
    const int kept = doc->undoStack()->count();
    QVERIFY(kept < 11 && kept >= 1);
    QCOMPARE(history->droppedSteps(), 11 - kept);
    QCOMPARE(dropped.count(), 1);
    QCOMPARE(dropped.last().at(0).toInt(), 11 - kept);
    // The newest steps are kept, the oldest went; the document itself is untouched.
    QCOMPARE(doc->undoStack()->text(kept - 1), lastText);
    QVERIFY(doc->fingerprint() == now);
    // Every kept step still undoes and redoes.
    for (int i = 0; i < kept; ++i)
        doc->undoStack()->undo();
    QVERIFY(!doc->undoStack()->canUndo());
    for (int i = 0; i < kept; ++i)
        doc->undoStack()->redo();
    QVERIFY(doc->fingerprint() == now);
    // Clearing the history resets the count.
    history->clear();
    QCOMPARE(history->droppedSteps(), 0);
}

void TestDocumentCore::historyBudgetKeepsCleanStateAndRedo()
{
    auto doc = makeDocument();
    UndoHistory *history = doc->history();
    // Big steps: each one rewrites every vertex of a 20k-vertex mesh.
    PUSH(std::make_unique<ImportMeshCommand>(doc.get(), bigMesh(), std::vector<MeshGroup>{},
                                             std::vector<Material>{}, QStringLiteral("big.obj")));
    pushWeightSteps(*doc, 6, 20000);
    const int steps = doc->undoStack()->count();
    QCOMPARE(steps, 7);
    doc->markSaved(); // clean at index 7
    doc->undoStack()->undo();
    doc->undoStack()->undo(); // index 5: two redo steps
    const QByteArray at5 = doc->fingerprint();
    const std::size_t total = history->memoryUsage();
    history->setBudget(total / 2);
    const int kept = doc->undoStack()->count();
    QVERIFY2(kept < steps, "the budget dropped nothing");
    QCOMPARE(doc->undoStack()->index(), 5 - (steps - kept));
    QVERIFY(doc->fingerprint() == at5);
    QVERIFY(doc->isModified());
    // The two redo steps survived and lead back to the saved state.
    doc->undoStack()->redo();
    doc->undoStack()->redo();
    QVERIFY(!doc->isModified());
    QVERIFY(doc->undoStack()->isClean());
}

void TestDocumentCore::historyBudgetDroppingTheSavedStateLeavesModified()
{
    auto doc = makeDocument();
    UndoHistory *history = doc->history();
    PUSH(std::make_unique<ImportMeshCommand>(doc.get(), bigMesh(), std::vector<MeshGroup>{},
                                             std::vector<Material>{}, QStringLiteral("big.obj")));
    doc->markSaved();
    pushWeightSteps(*doc, 4, 20000);
    history->setBudget(1);
    QCOMPARE(doc->undoStack()->count(), 1); // only the step that made the current state
    QVERIFY(doc->isModified());
    // Undoing everything left cannot reach the saved state (it was dropped).
    doc->undoStack()->undo();
    QVERIFY(doc->isModified());
}

void TestDocumentCore::meshMemoryEstimateGrowsWithTheMesh()
{
    const auto flat = [](double u, double v) { return Eigen::Vector3d(u, v, 0.0); };
    const std::size_t small = meshMemoryUsage(testmeshes::gridMesh(10, 10, flat));
    const std::size_t large = meshMemoryUsage(testmeshes::gridMesh(100, 100, flat));
    QVERIFY(small > 0);
    // 100 times the vertices: the estimate follows within a factor of two either way.
    QVERIFY2(large > 50 * small && large < 200 * small,
             qPrintable(QStringLiteral("%1 vs %2").arg(small).arg(large)));
    // A 10k-vertex, 20k-triangle mesh holds at least its points, normals and corner data.
    QVERIFY(large > 10000 * 24 + 60000 * 20);
}

QTEST_GUILESS_MAIN(TestDocumentCore)
#include "tst_documentcore.moc"
