// `marionette [--screenshot OUT.png] [--view V] [--size WxH] [FILE]`: parsing, and the real
// binary's exit codes and screenshot output.
#include "editor/application/commandline.h"

#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

using namespace marionette;

class TestCommandLine : public QObject
{
    Q_OBJECT

private:
    static CommandLine::Outcome parse(const QStringList &args, CommandLineOptions *options,
                                      QString *message)
    {
        return CommandLine::parse(QStringList{QStringLiteral("marionette")} + args, options,
                                  message);
    }

    static QString binary() { return QStringLiteral(MARIONETTE_BINARY_DIR "/editor/marionette"); }

private Q_SLOTS:
    void defaultsOpenTheEditor()
    {
        CommandLineOptions options;
        QString message;
        QCOMPARE(parse({}, &options, &message), CommandLine::Outcome::Run);
        QVERIFY(!options.screenshot());
        QVERIFY(options.file.isEmpty());
        QVERIFY(!options.view.has_value());
        QCOMPARE(options.size, QSize(1280, 800));
    }

    void screenshotOptions()
    {
        CommandLineOptions options;
        QString message;
        QCOMPARE(parse({"--screenshot", "out.png", "--view", "side", "--size", "640x480",
                        "--shading", "xray", "body.ms3d"},
                       &options, &message),
                 CommandLine::Outcome::Run);
        QCOMPARE(options.screenshotPath, QStringLiteral("out.png"));
        QCOMPARE(options.view, std::optional<ViewKind>(ViewKind::Side));
        QCOMPARE(options.size, QSize(640, 480));
        QCOMPARE(options.shading, ShadingMode::XRay);
        QCOMPARE(options.file, QStringLiteral("body.ms3d"));
    }

    void badUsage_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("mentions");
        QTest::newRow("unknown view") << QStringList{"--view", "back"} << "back";
        QTest::newRow("unknown shading") << QStringList{"--shading", "toon"} << "toon";
        QTest::newRow("size without x") << QStringList{"--size", "640"} << "640";
        QTest::newRow("size too small") << QStringList{"--size", "4x4"} << "4x4";
        QTest::newRow("size not a number") << QStringList{"--size", "wide x tall"} << "wide";
        QTest::newRow("two files") << QStringList{"a.ms3d", "b.ms3d"} << "b.ms3d";
        QTest::newRow("unknown option") << QStringList{"--frobnicate"} << "frobnicate";
        QTest::newRow("screenshot without file") << QStringList{"--screenshot"} << "screenshot";
    }

    void badUsage()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, mentions);
        CommandLineOptions options;
        QString message;
        QCOMPARE(parse(args, &options, &message), CommandLine::Outcome::UsageError);
        QVERIFY2(message.contains(mentions), qPrintable(message));
    }

    void helpExits()
    {
        CommandLineOptions options;
        QString message;
        QCOMPARE(parse({"--help"}, &options, &message), CommandLine::Outcome::Exit);
        QVERIFY(message.contains(QStringLiteral("--screenshot")));
        QVERIFY(message.contains(QStringLiteral("--view")));
    }

    void binaryRejectsBadUsageWithExitCode2()
    {
        QProcess process;
        process.start(binary(), {"--screenshot", "x.png", "--size", "huge"});
        QVERIFY(process.waitForFinished(30000));
        QCOMPARE(process.exitCode(), 2);
        QVERIFY(QString::fromLocal8Bit(process.readAllStandardError()).contains("huge"));
    }

    void binaryReportsUnreadableFileWithExitCode1()
    {
        QTemporaryDir dir;
        const QString missing = dir.filePath("missing.ms3d");
        QProcess process;
        process.start(binary(), {"--screenshot", dir.filePath("out.png"), missing});
        QVERIFY(process.waitForFinished(60000));
        QCOMPARE(process.exitCode(), 1);
        const QString err = QString::fromLocal8Bit(process.readAllStandardError());
        QVERIFY2(err.contains("missing.ms3d"), qPrintable(err));
        QVERIFY(!QFile::exists(dir.filePath("out.png")));
    }

    void binaryRendersTheSampleHumanoid_data()
    {
        QTest::addColumn<QString>("view");
        QTest::addColumn<QSize>("size");
        QTest::newRow("quad") << "quad" << QSize(640, 400);
        QTest::newRow("front") << "front" << QSize(320, 480);
    }

    void binaryRendersTheSampleHumanoid()
    {
        QFETCH(QString, view);
        QFETCH(QSize, size);
        QTemporaryDir dir;
        const QString out = dir.filePath("shot.png");
        QProcess process;
        process.start(binary(), {"--screenshot", out, "--view", view, "--size",
                                 QStringLiteral("%1x%2").arg(size.width()).arg(size.height())});
        QVERIFY(process.waitForFinished(120000));
        QVERIFY2(process.exitCode() == 0, process.readAllStandardError().constData());
        const QImage image(out);
        QVERIFY(!image.isNull());
        QCOMPARE(image.size(), size);
        // The mannequin is drawn: the picture is not one flat colour.
        const QRgb corner = image.pixel(0, 0);
        int different = 0;
        for (int y = 0; y < image.height(); y += 4)
            for (int x = 0; x < image.width(); x += 4)
                different += image.pixel(x, y) != corner;
        QVERIFY2(different > 100, qPrintable(QString::number(different)));
    }
};

QTEST_MAIN(TestCommandLine)
#include "tst_commandline.moc"
