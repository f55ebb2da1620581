#pragma once

// Checks shared by the undo-command tests: redo/undo/redo comparison of the whole document and
// push/refuse helpers.

#include "commandtestfixture.h"

#include "model/commands/documentcommand.h"

#include <QTest>
#include <QUndoStack>

#include <memory>

namespace marionette::testing {

inline constexpr double kTol = 1e-12;

inline bool near(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double tol = kTol)
{
    return (a - b).cwiseAbs().maxCoeff() <= tol;
}

inline QByteArray describe(const Eigen::Vector3d &v)
{
    return QByteArray::number(v.x(), 'g', 17) + ", " + QByteArray::number(v.y(), 'g', 17) + ", " +
           QByteArray::number(v.z(), 'g', 17);
}

#define VERIFY_NEAR(a, b) QVERIFY2(near((a), (b)), describe(a) + " vs " + describe(b))

/// The document right after the command was pushed is `b`; undo must give back `a` exactly and
/// redo `b` exactly (twice, to catch commands whose second redo differs from the first).
inline void checkUndoRedo(Document &doc, const QByteArray &a)
{
    const QByteArray b = doc.fingerprint();
    QVERIFY2(a != b, "the command changed nothing");
    for (int round = 0; round < 2; ++round) {
        doc.undoStack()->undo();
        QVERIFY2(doc.fingerprint() == a, "undo did not restore the document exactly");
        doc.undoStack()->redo();
        QVERIFY2(doc.fingerprint() == b, "redo did not reproduce the document exactly");
    }
}

inline std::unique_ptr<Document> makeDocument()
{
    auto doc = std::make_unique<Document>();
    doc->resetContent(makeContent());
    return doc;
}

/// Pushes a command that must be accepted.
#define PUSH(command)                                                                              \
    do {                                                                                           \
        QString pushError;                                                                         \
        QVERIFY2(pushCommand((command), &pushError), qPrintable(pushError));                       \
    } while (false)

/// A command that must be refused with a message, leaving document and stack alone.
#define REFUSE(doc, command)                                                                       \
    do {                                                                                           \
        const QByteArray refuseBefore = (doc).fingerprint();                                       \
        const int refuseCount = (doc).undoStack()->count();                                        \
        QString refuseError;                                                                       \
        QVERIFY(!pushCommand((command), &refuseError));                                            \
        QVERIFY2(!refuseError.isEmpty(), "a refusal must say why");                                \
        QVERIFY((doc).fingerprint() == refuseBefore);                                              \
        QCOMPARE((doc).undoStack()->count(), refuseCount);                                         \
    } while (false)

} // namespace marionette::testing
