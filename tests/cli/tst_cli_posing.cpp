// marionette-cli ik, pose --random, rom, reach and dh --from, and the limit modes in SKEL.json:
// IK results checked with `fk` (the pose JSON ik prints is what fk reads), random poses within
// the limits and repeatable, ROM sweeps min → max → min, reach clouds inside the arm's length,
// DH chains whose T equals fk; and every bad input with its documented exit code.

#include "clitestmodels.h"
#include "clitestutil.h"

#include "cli/posejson.h"
#include "cli/skeletonjson.h"

#include "kinematics/randompose.h"
#include "kinematics/rotation.h"

#include "../kinematics/humanarm.h"

#include <QTemporaryDir>

#include <cmath>
#include <limits>

namespace {

/// The world translation of joint `name` in fk's output.
Eigen::Vector3d fkPosition(const QJsonObject &fk, const QString &name)
{
    for (const QJsonValue &j : fk["joints"].toArray()) {
        if (j["name"].toString() == name) {
            const std::vector<double> w = clitest::numbers(j["world"]);
            return {w[3], w[7], w[11]};
        }
    }
    return Eigen::Vector3d::Constant(NAN);
}

std::vector<double> fkMatrix(const QJsonObject &fk, const QString &name)
{
    for (const QJsonValue &j : fk["joints"].toArray())
        if (j["name"].toString() == name)
            return clitest::numbers(j["world"]);
    return {};
}

Eigen::Vector3d triple(const QJsonValue &v)
{
    const std::vector<double> n = clitest::numbers(v);
    return n.size() == 3 ? Eigen::Vector3d(n[0], n[1], n[2]) : Eigen::Vector3d::Constant(NAN);
}

/// PLY header's "element vertex N".
int plyVertexCount(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return -1;
    while (!f.atEnd()) {
        const QByteArray line = f.readLine().trimmed();
        if (line.startsWith("element vertex "))
            return line.mid(15).toInt();
        if (line == "end_header")
            break;
    }
    return -1;
}

} // namespace

class TestCliPosing : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QDir dir() const { return QDir(m_dir.path()); }
    QString m_arm;   ///< SKEL.json of the 7-joint arm (swing-twist shoulder)
    QString m_model; ///< the two-joint rigged mesh, b limited to x ∈ [-45°, 45°]
    QString m_chain; ///< a four-joint chain with keys (info model)
    marionette::SkeletonDescription m_armDescription;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_armDescription = testsupport::humanArm(true);
        m_arm = clitest::write(dir(), "arm.json", skeletonjson::write(m_armDescription).toJson());
        m_model = clitest::writeModel(dir(), "limited.ms3d", clitest::twoJointModel(true));
        m_chain = clitest::writeModel(dir(), "chain.ms3d", clitest::infoModel());
        QVERIFY(!m_model.isEmpty() && !m_chain.isEmpty());
    }

    void skeletonJsonCarriesTheLimitModes()
    {
        // What write() gives, parse() reads back: modes, locks and swing-twist included.
        QString error;
        marionette::SkeletonDescription back;
        QVERIFY2(skeletonjson::parse(skeletonjson::write(m_armDescription), &back, &error),
                 qPrintable(error));
        for (std::size_t i = 0; i < back.joints.size(); ++i) {
            const marionette::DofLimits &a = m_armDescription.joints[i].limits,
                                        &b = back.joints[i].limits;
            QCOMPARE(b.mode, a.mode);
            QCOMPARE(b.locked, a.locked);
            for (int k = 0; k < 4; ++k)
                QVERIFY(std::abs(b.swingTwist.swing[k] - a.swingTwist.swing[k]) < 1e-12);
            QVERIFY((b.swingTwist.twistAxis - a.swingTwist.twistAxis).norm() < 1e-12);
        }
        // Hand-written: one half-angle for all four, the swing axis chosen, a locked twist.
        const QJsonDocument doc = QJsonDocument::fromJson(R"({"joints":[{"name":"s",
            "swing_twist":{"twist_axis":[0,-2,0],"swing_deg":45,"locked":["twist"]},
            "locked":["x"]}]})");
        QVERIFY(skeletonjson::parse(doc, &back, &error));
        const marionette::DofLimits &l = back.joints[0].limits;
        QCOMPARE(l.mode, marionette::LimitMode::SwingTwist);
        QVERIFY((l.swingTwist.twistAxis - Eigen::Vector3d(0, -1, 0)).norm() < 1e-15);
        QVERIFY(std::abs(l.swingTwist.swing[3] - std::numbers::pi / 4) < 1e-15);
        QVERIFY(l.swingTwist.twistLocked && l.locked[0]);
    }

    void badLimitsAreReported_data()
    {
        QTest::addColumn<QByteArray>("joint");
        QTest::addColumn<QString>("message");
        QTest::newRow("min > max") << QByteArray(R"("limits_deg":{"y":[30,-30]})")
                                   << "joint 's': 'limits_deg.y' min 30 is greater than max -30";
        QTest::newRow("unknown lock") << QByteArray(R"("locked":["w"])")
                                      << "joint 's': 'locked' must be an array of names from: "
                                         "x, y, z";
        QTest::newRow("no twist axis") << QByteArray(R"("swing_twist":{"swing_deg":30})")
                                       << "joint 's': 'swing_twist.twist_axis' must be 3 numbers";
        QTest::newRow("half-angle beyond 180")
            << QByteArray(R"("swing_twist":{"twist_axis":[0,1,0],"swing_deg":[10,20,200,30]})")
            << "joint 's': 'swing_twist.swing_deg' must be 4 half-angles";
        QTest::newRow("twist min > max")
            << QByteArray(R"("swing_twist":{"twist_axis":[0,1,0],"twist_deg":[40,-40]})")
            << "joint 's': 'swing_twist.twist_deg' must be [min, max]";
        QTest::newRow("swing axis along the twist")
            << QByteArray(R"("swing_twist":{"twist_axis":[0,1,0],"swing_axis":[0,3,0]})")
            << "joint 's': 'swing_twist.swing_axis' must be 3 numbers not along the twist axis";
        QTest::newRow("unknown mode") << QByteArray(R"("limit_mode":"cone")")
                                      << "joint 's': 'limit_mode' must be euler_box or swing_twist";
    }

    void badLimitsAreReported()
    {
        QFETCH(QByteArray, joint);
        QFETCH(QString, message);
        const QString path =
            clitest::write(dir(), "bad.json", R"({"joints":[{"name":"s",)" + joint + "}]}");
        const clitest::Result r = clitest::run({"fk", "--skeleton", path});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.errorLine().startsWith("marionette-cli: " + path + ": " + message),
                 qPrintable(r.errorLine()));
    }

    void ikReachesWhatFkComputes()
    {
        // A reachable target: where a legal pose puts the fingertip (fk of it).
        auto skeleton = marionette::Skeleton::build(m_armDescription, nullptr);
        marionette::RandomPose random(21);
        marionette::Pose goal = random.generate(*skeleton);
        goal.angles[0].setZero();
        QJsonObject angles;
        for (int i = 0; i < skeleton->jointCount(); ++i)
            angles[QString::fromStdString(skeleton->names()[i])] =
                QJsonArray{marionette::radiansToDegrees(goal.angles[i].x()),
                           marionette::radiansToDegrees(goal.angles[i].y()),
                           marionette::radiansToDegrees(goal.angles[i].z())};
        const QString goalPath =
            clitest::write(dir(), "goal.json", QJsonObject{{"angles_deg", angles}});
        const clitest::Result fk = clitest::run({"fk", "--skeleton", m_arm, "--pose", goalPath});
        QCOMPARE(fk.exitCode, 0);
        const Eigen::Vector3d target = fkPosition(fk.json(), "fingertip");

        const clitest::Result r = clitest::run(
            {"ik", m_arm, "--effector", "fingertip", "--target",
             QString::number(target.x(), 'g', 17), QString::number(target.y(), 'g', 17),
             QString::number(target.z(), 'g', 17), "--chain", "7"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.isEmpty(), r.err.constData());
        const QJsonObject o = r.json();
        QVERIFY(o["converged"].toBool());
        QVERIFY(o["distance"].toDouble() < 1e-3);
        QCOMPARE(o["chain"].toArray().size(), 7);
        // The printed pose is POSE.json: fk of it puts the fingertip where ik says, on the
        // target; and within the limits (--clamp changes nothing).
        const QString solved = clitest::write(dir(), "solved.json", r.out);
        const clitest::Result check =
            clitest::run({"fk", "--skeleton", m_arm, "--pose", solved, "--clamp"});
        QCOMPARE(check.exitCode, 0);
        QCOMPARE(check.json()["clamped"].toArray(), QJsonArray());
        const Eigen::Vector3d reached = fkPosition(check.json(), "fingertip");
        QVERIFY((reached - triple(o["reached"])).norm() < 1e-9);
        QVERIFY((reached - target).norm() < 1e-3);
    }

    void ikPinsAndChain()
    {
        // With the elbow pinned the chain is elbow..finger; the elbow does not move.
        const clitest::Result rest = clitest::run({"fk", "--skeleton", m_arm});
        const Eigen::Vector3d elbow = fkPosition(rest.json(), "elbow");
        const Eigen::Vector3d target = elbow + Eigen::Vector3d(0.1, -0.3, 0.2);
        const clitest::Result r = clitest::run(
            {"ik", m_arm, "--effector", "fingertip", "--target", QString::number(target.x()),
             QString::number(target.y()), QString::number(target.z()), "--pin", "elbow"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.json()["chain"].toArray().first().toString(), QStringLiteral("elbow"));
        const QString solved = clitest::write(dir(), "pinned.json", r.out);
        const clitest::Result check = clitest::run({"fk", "--skeleton", m_arm, "--pose", solved});
        QVERIFY((fkPosition(check.json(), "elbow") - elbow).norm() < 1e-12);
        // --chain 2: only finger and hand.
        const clitest::Result two = clitest::run(
            {"ik", m_arm, "--effector", "fingertip", "--target", "0.2,1.1,0.1", "--chain", "2"});
        QCOMPARE(two.exitCode, 0);
        QCOMPARE(two.json()["chain"].toArray(), (QJsonArray{"hand", "finger"}));
    }

    void ikUnreachableIsBestEffort()
    {
        const clitest::Result r =
            clitest::run({"ik", m_arm, "--effector", "fingertip", "--target", "3", "1.5", "0"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = r.json();
        QVERIFY(!o["converged"].toBool());
        // Stretched towards it: the distance left is the target's distance beyond the reach.
        QVERIFY(o["distance"].toDouble() > 2.0);
        QVERIFY(r.errorLine().contains("the target was not reached"));
        QVERIFY(r.errorLine().contains(QString::number(o["distance"].toDouble())));
    }

    void ikBadInput_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("message");
        const QString arm = QStringLiteral("ARM");
        QTest::newRow("NaN target")
            << QStringList{arm, "--effector", "fingertip", "--target", "nan", "0", "0"} << 2
            << "--target must be three finite numbers";
        QTest::newRow("two numbers")
            << QStringList{arm, "--effector", "fingertip", "--target", "1,2"} << 2
            << "--target must be three finite numbers";
        QTest::newRow("no target") << QStringList{arm, "--effector", "fingertip"} << 2
                                   << "--effector and --target are required";
        QTest::newRow("unknown effector")
            << QStringList{arm, "--effector", "thumb", "--target", "0", "0", "0"} << 1
            << "no joint 'thumb'";
        QTest::newRow("unknown pin") << QStringList{arm, "--effector", "fingertip", "--target", "0",
                                                    "0", "0",          "--pin",     "knee"}
                                     << 1 << "no joint 'knee'";
        QTest::newRow("effector pinned")
            << QStringList{arm, "--effector", "fingertip", "--target", "0",
                           "0", "0",          "--pin",     "fingertip"}
            << 2 << "cannot be pinned";
        QTest::newRow("chain 0") << QStringList{arm, "--effector", "fingertip", "--target", "0",
                                                "0", "0",          "--chain",   "0"}
                                 << 2 << "--chain must be a whole number";
    }

    void ikBadInput()
    {
        QFETCH(QStringList, arguments);
        QFETCH(int, exitCode);
        QFETCH(QString, message);
        arguments.replaceInStrings(QStringLiteral("ARM"), m_arm);
        arguments.prepend(QStringLiteral("ik"));
        const clitest::Result r = clitest::run(arguments);
        QCOMPARE(r.exitCode, exitCode);
        QVERIFY(r.out.isEmpty());
        QVERIFY2(r.err.contains(message.toUtf8()), r.err.constData());
    }

    void randomPoseIsSeededAndLegal()
    {
        const QString out1 = dir().filePath("r1.obj"), out2 = dir().filePath("r2.obj");
        const QString pose1 = dir().filePath("r1.json");
        const clitest::Result a =
            clitest::run({"pose", m_model, out1, "--random", "--seed", "4", "--save-pose", pose1});
        QCOMPARE(a.exitCode, 0);
        QVERIFY2(a.err.isEmpty(), a.err.constData());
        // The saved pose reproduces the mesh; it is within b's limits (±45° on x).
        QCOMPARE(clitest::run({"pose", m_model, out2, "--pose", pose1}).exitCode, 0);
        QCOMPARE(clitest::objVertices(out1), clitest::objVertices(out2));
        QJsonDocument saved;
        {
            QFile f(pose1);
            QVERIFY(f.open(QIODevice::ReadOnly));
            saved = QJsonDocument::fromJson(f.readAll());
        }
        const double bx = saved["angles_deg"]["b"].toArray()[0].toDouble();
        QVERIFY(std::abs(bx) <= 45.0);
        // Same seed, same mesh; another seed, another one.
        const QString out3 = dir().filePath("r3.obj");
        QCOMPARE(clitest::run({"pose", m_model, out3, "--random", "--seed", "4"}).exitCode, 0);
        QCOMPARE(clitest::objVertices(out3), clitest::objVertices(out1));
        QCOMPARE(clitest::run({"pose", m_model, out3, "--random", "--seed", "5"}).exitCode, 0);
        QVERIFY(clitest::objVertices(out3) != clitest::objVertices(out1));
        // Bad usage.
        QCOMPARE(clitest::run({"pose", m_model, out3, "--random", "--pose", pose1}).exitCode, 2);
        QCOMPARE(clitest::run({"pose", m_model, out3, "--random", "--seed", "x"}).exitCode, 2);
        const clitest::Result noFolder = clitest::run(
            {"pose", m_model, out3, "--random", "--save-pose", dir().filePath("no/such.json")});
        QCOMPARE(noFolder.exitCode, 1);
    }

    void poseNamingBadAnglesLosesNothing()
    {
        const QString out = dir().filePath("untouched.obj");
        // JSON has no NaN and Qt refuses 1e999 as a number: bad input naming the file.
        const QString nanPose =
            clitest::write(dir(), "inf.json", R"({"angles_deg":{"b":[1e999]}})");
        const clitest::Result r = clitest::run({"pose", m_model, out, "--pose", nanPose});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.errorLine().startsWith("marionette-cli: " + nanPose + ": "),
                 qPrintable(r.errorLine()));
        QVERIFY(!QFile::exists(out));
        // A document built in memory can hold infinity; the reader refuses it by name.
        auto skeleton = marionette::Skeleton::build(m_armDescription, nullptr);
        marionette::Pose pose;
        QString error;
        const QJsonDocument inf(QJsonObject{
            {"angles_deg",
             QJsonObject{{"elbow", QJsonArray{std::numeric_limits<double>::infinity()}}}}});
        QVERIFY(!posejson::parse(inf, *skeleton, &pose, &error));
        QCOMPARE(error, QStringLiteral("joint 'elbow': an angle is not a finite number"));
        const QString unknown =
            clitest::write(dir(), "unknown.json", R"({"angles_deg":{"zz":[1]}})");
        QCOMPARE(clitest::run({"pose", m_model, out, "--pose", unknown}).errorLine(),
                 "marionette-cli: " + unknown + ": unknown joint 'zz'");
        QVERIFY(!QFile::exists(out));
    }

    void romSweepsTheRange()
    {
        const QString out = dir().filePath("rom");
        const clitest::Result r =
            clitest::run({"rom", m_model, "--joint", "b", "--axis", "x", "--steps", "4", out});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray frames = r.json()["frames"].toArray();
        QCOMPARE(frames.size(), 7);
        const double expected[] = {-45, -15, 15, 45, 15, -15, -45};
        for (int i = 0; i < 7; ++i) {
            const QJsonObject f = frames[i].toObject();
            QVERIFY(QFile::exists(f["file"].toString()));
            QVERIFY(std::abs(f["angles_deg"].toArray()[0].toDouble() - expected[i]) < 1e-9);
        }
        // Frames 1 and 5 are the same pose, and the first and last are the minimum.
        QCOMPARE(clitest::objVertices(frames[1]["file"].toString()),
                 clitest::objVertices(frames[5]["file"].toString()));
        QVERIFY(clitest::objVertices(frames[0]["file"].toString()) !=
                clitest::objVertices(frames[3]["file"].toString()));
        // Bad input and usage.
        QCOMPARE(clitest::run({"rom", m_model, "--joint", "q", "--axis", "x", "--steps", "4", out})
                     .errorLine(),
                 "marionette-cli: " + m_model + ": no joint 'q'");
        const clitest::Result twist =
            clitest::run({"rom", m_model, "--joint", "b", "--axis", "twist", "--steps", "4", out});
        QCOMPARE(twist.exitCode, 1);
        QVERIFY(twist.errorLine().contains("has no twist motion"));
        QCOMPARE(clitest::run({"rom", m_model, "--joint", "b", "--axis", "w", "--steps", "4", out})
                     .exitCode,
                 2);
        QCOMPARE(clitest::run({"rom", m_model, "--joint", "b", "--axis", "x", "--steps", "1", out})
                     .exitCode,
                 2);
    }

    void reachCloudAndHull()
    {
        const QString cloud = dir().filePath("reach.ply"), hull = dir().filePath("hull.obj");
        const clitest::Result r =
            clitest::run({"reach", m_arm, "--effector", "fingertip", "--samples", "20000",
                          "--chain", "7", cloud, "--hull", hull, "--voxel", "0.05"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.isEmpty(), r.err.constData());
        QCOMPARE(plyVertexCount(cloud), 20000);
        const QJsonObject o = r.json();
        QCOMPARE(o["chain"].toArray().size(), 7);
        // Inside the arm's stretched length (0.82 m) around the clavicle's pivot (0.03, 1.45,
        // 0.02): the bounds cannot be wider.
        const Eigen::Vector3d lo = triple(o["min"]), hi = triple(o["max"]);
        const Eigen::Vector3d pivot(0.03, 1.45, 0.02);
        QVERIFY(((hi - pivot).array() <= 0.82 + 1e-9).all());
        QVERIFY(((pivot - lo).array() <= 0.82 + 1e-9).all());
        const QJsonObject h = o["hull"].toObject();
        QVERIFY(h["volume"].toDouble() > 0.0);
        QVERIFY(h["volume"].toDouble() < 4.0 / 3.0 * std::numbers::pi * std::pow(0.82 + 0.1, 3));
        QVERIFY(clitest::objFaceCount(hull) > 0);
        QCOMPARE(clitest::run({"reach", m_arm, "--effector", "fingertip", "--samples", "0", cloud})
                     .exitCode,
                 2);
        QCOMPARE(clitest::run({"reach", m_arm, "--effector", "fingertip", "--samples", "10",
                               dir().filePath("reach.obj")})
                     .exitCode,
                 2);
        QCOMPARE(clitest::run({"reach", m_arm, "--effector", "chest", "--samples", "10", cloud})
                     .exitCode,
                 2); // a root: nothing above it moves
    }

    void dhChainOfAModelEqualsFk()
    {
        const QString posePath =
            clitest::write(dir(), "chainpose.json",
                           QJsonObject{{"angles_deg", QJsonObject{{"root", QJsonArray{10, 20, 30}},
                                                                  {"spine", QJsonArray{-15, 5, 40}},
                                                                  {"neck", QJsonArray{25, -35, 5}},
                                                                  {"head", QJsonArray{3, 4, 5}}}}});
        const clitest::Result r =
            clitest::run({"dh", "--from", m_chain, "--chain", "spine", "head", "--pose", posePath});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = r.json();
        QCOMPARE(o["chain"].toArray(), (QJsonArray{"spine", "neck", "head"}));
        QVERIFY(!o["links"].toArray().isEmpty());
        QCOMPARE(o["A"].toArray().size(), o["links"].toArray().size());
        // T = A_1…A_n equals END in the frame of ROOT's parent, by fk: W(root)⁻¹·W(head).
        const clitest::Result fk = clitest::run({"fk", "--skeleton", m_chain, "--pose", posePath});
        QCOMPARE(fk.exitCode, 0);
        auto matrix = [](const std::vector<double> &v) {
            Eigen::Matrix4d m;
            for (int i = 0; i < 16; ++i)
                m(i / 4, i % 4) = v[i];
            return m;
        };
        const Eigen::Matrix4d expected =
            matrix(fkMatrix(fk.json(), "root")).inverse() * matrix(fkMatrix(fk.json(), "head"));
        QVERIFY((matrix(clitest::numbers(o["T"])) - expected).cwiseAbs().maxCoeff() < 1e-9);
        QVERIFY((matrix(clitest::numbers(o["fk"])) - expected).cwiseAbs().maxCoeff() < 1e-12);
        // A chain that is not a chain, and bad usage.
        const clitest::Result notChain =
            clitest::run({"dh", "--from", m_chain, "--chain", "head", "spine"});
        QCOMPARE(notChain.exitCode, 1);
        QCOMPARE(notChain.errorLine(),
                 "marionette-cli: " + m_chain +
                     ": 'spine' is not below 'head': there is no chain from head to spine");
        QCOMPARE(clitest::run({"dh", "--from", m_chain}).exitCode, 2);
        QCOMPARE(clitest::run({"dh", "--from", m_chain, "--chain", "spine", "jaw"}).exitCode, 1);
        QCOMPARE(clitest::run({"dh", "--table", posePath, "--from", m_chain}).exitCode, 2);
    }
};

QTEST_GUILESS_MAIN(TestCliPosing)
#include "tst_cli_posing.moc"
