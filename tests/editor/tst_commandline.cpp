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

    void binaryRendersTexturedCharacter()
    {
        // A real MilkShape character, its textures found beside it in textures/: with
        // --shading textured the skin, hair and clothes show instead of the solid mode's clay.
        const QString file =
            QStringLiteral(MARIONETTE_SHARED_DIR "/testdata/ms3d/glscene_Woman4.ms3d");
        if (!QFile::exists(file)) {
            if (qgetenv("CI") == "true")
                QFAIL(qPrintable(QStringLiteral("%1 missing on CI").arg(file)));
            QSKIP(qPrintable(
                QStringLiteral("%1 missing (a fresh clone has no ../shared)").arg(file)));
        }
        CommandLineOptions options;
        QString message;
        QCOMPARE(parse({"--screenshot", "x.png", "--shading", "textured", "body.ms3d"}, &options,
                       &message),
                 CommandLine::Outcome::Run);
        QCOMPARE(options.shading, ShadingMode::Textured);

        QTemporaryDir dir;
        auto shoot = [&](const QString &shading) {
            const QString out = dir.filePath(shading + QStringLiteral(".png"));
            QProcess process;
            process.start(binary(), {"--screenshot", out, "--view", "front", "--size", "400x600",
                                     "--shading", shading, file});
            if (!process.waitForFinished(120000) || process.exitCode() != 0)
                return QImage();
            // Every texture was found: nothing reported.
            if (process.readAllStandardError().contains("texture"))
                return QImage();
            return QImage(out);
        };
        const QImage solid = shoot(QStringLiteral("solid"));
        const QImage textured = shoot(QStringLiteral("textured"));
        QVERIFY(!solid.isNull() && !textured.isNull());
        // Warm skin pixels (red over green over blue) only come from the texture.
        auto skin = [](const QImage &image) {
            int n = 0;
            for (int y = 0; y < image.height(); y += 2) {
                for (int x = 0; x < image.width(); x += 2) {
                    const QColor c(image.pixel(x, y));
                    n += c.red() > c.green() + 20 && c.green() > c.blue() + 10;
                }
            }
            return n;
        };
        QVERIFY2(skin(textured) > skin(solid) + 300,
                 qPrintable(QStringLiteral("%1 vs %2").arg(skin(textured)).arg(skin(solid))));
    }
};

QTEST_MAIN(TestCommandLine)
#include "tst_commandline.moc"
