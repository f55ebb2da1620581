#pragma once

// A test that cannot run here (no ../shared test data, no Assimp, no KDL) skips with a message
// on a developer's machine, and fails in CI (CI=true), where everything it needs is installed:
// a suite must not pass there by skipping (issue 10 §5). tests/checkrequirements.cmake fails
// the run when CI lacks a test that was not even built (Assimp, KDL).

#include <QtGlobal>
#include <QtTest>

/// True when the tests run in CI (the CI environment variable is "true").
inline bool marionetteInCi()
{
    return qEnvironmentVariable("CI") == QLatin1String("true");
}

/// QSKIP(message) outside CI, QFAIL("CI=true: " message) in CI. `message` is a const char *.
#define MARIONETTE_SKIP(message)                                                                   \
    do {                                                                                           \
        if (marionetteInCi())                                                                      \
            QFAIL(qPrintable(QStringLiteral("CI=true, so this must not be skipped: %1")            \
                                 .arg(QString::fromUtf8(message))));                               \
        QSKIP(message);                                                                            \
    } while (false)
