// marionette-cli speaks the user's language: messages (its own and the model's file errors) in
// Spanish when the environment asks for it, English otherwise; JSON output is never translated.
#include "clitestutil.h"

#include <QTemporaryDir>
#include <QTest>

using namespace clitest;

class TestCliLanguage : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

private Q_SLOTS:
    void fileErrorsInTheUsersLanguage()
    {
        // Not an MS3D file: the reader's message (model layer) through the CLI.
        const QString bad =
            write(QDir(m_dir.path()), QStringLiteral("bad.ms3d"), QByteArray(64, 'x'));
        const Result english = run({QStringLiteral("info"), bad});
        QCOMPARE(english.exitCode, 1);
        QVERIFY2(english.errorLine().contains(QStringLiteral("not a MilkShape 3D file")),
                 english.err.constData());
        const Result spanish = run({QStringLiteral("info"), bad}, QStringLiteral("es"));
        QCOMPARE(spanish.exitCode, 1);
        QVERIFY2(spanish.errorLine().contains(QStringLiteral("no es un archivo de MilkShape 3D")),
                 spanish.err.constData());
        QVERIFY(spanish.errorLine().contains(bad)); // still names the file
    }

    void usageInTheUsersLanguage()
    {
        const Result english = run({QStringLiteral("--help")});
        QCOMPARE(english.exitCode, 0);
        QVERIFY(english.out.contains("Commands:"));
        const Result spanish = run({QStringLiteral("--help")}, QStringLiteral("es"));
        QCOMPARE(spanish.exitCode, 0);
        QVERIFY2(!spanish.out.contains("Commands:"), spanish.out.constData());
        // Command names stay as they are typed.
        for (const char *command : {"fk", "dh", "info", "convert", "rig", "pose"})
            QVERIFY(spanish.out.contains(command));
    }

    void jsonIsNotTranslated()
    {
        const QString skeleton =
            write(QDir(m_dir.path()), QStringLiteral("skel.json"),
                  QByteArray(R"({"joints":[{"name":"root","parent":null,"offset":[0,1,0]}]})"));
        const Result english = run({QStringLiteral("fk"), QStringLiteral("--skeleton"), skeleton});
        const Result spanish = run({QStringLiteral("fk"), QStringLiteral("--skeleton"), skeleton},
                                   QStringLiteral("es"));
        QCOMPARE(english.exitCode, 0);
        QCOMPARE(spanish.out, english.out);
    }
};

QTEST_MAIN(TestCliLanguage)
#include "tst_cli_language.moc"
