#include "kinematics/doflimits.h"
#include "kinematics/rotation.h"

#include <QtTest>

#include <cmath>
#include <limits>
#include <numbers>

using namespace marionette;

class TestDofLimits : public QObject
{
    Q_OBJECT

private slots:
    void invalidDegrees_data()
    {
        QTest::addColumn<double>("minDeg");
        QTest::addColumn<double>("maxDeg");
        QTest::addColumn<int>("issue");
        QTest::addColumn<QString>("message");
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        QTest::newRow("min > max") << 10.0 << -5.0 << int(LimitIssue::MinGreaterThanMax)
                                   << "min 10 is greater than max -5 (degrees)";
        QTest::newRow("NaN min") << nan << 0.0 << int(LimitIssue::NotFinite)
                                 << "limit is not a finite number";
        QTest::newRow("NaN max") << 0.0 << nan << int(LimitIssue::NotFinite)
                                 << "limit is not a finite number";
        QTest::newRow("infinite max")
            << 0.0 << inf << int(LimitIssue::NotFinite) << "limit is not a finite number";
        QTest::newRow("min below -360") << -400.0 << 0.0 << int(LimitIssue::BeyondFullTurn)
                                        << "limit [-400, 0] degrees is beyond ±360";
        QTest::newRow("max above 360") << 0.0 << 360.5 << int(LimitIssue::BeyondFullTurn)
                                       << "limit [0, 360.5] degrees is beyond ±360";
    }

    void invalidDegrees()
    {
        QFETCH(double, minDeg);
        QFETCH(double, maxDeg);
        QFETCH(int, issue);
        QFETCH(QString, message);
        QCOMPARE(int(AxisLimit::checkDegrees(minDeg, maxDeg)), issue);
        AxisLimit limit{0.5, 0.75};
        std::string error;
        QVERIFY(!AxisLimit::fromDegrees(minDeg, maxDeg, &limit, &error));
        QCOMPARE(QString::fromStdString(error), message);
        // A rejected limit leaves the output alone.
        QCOMPARE(limit.min, 0.5);
        QCOMPARE(limit.max, 0.75);
    }

    void validDegrees()
    {
        AxisLimit limit;
        std::string error;
        QVERIFY(AxisLimit::fromDegrees(-45, 90, &limit, &error));
        QVERIFY(error.empty());
        QCOMPARE(limit.min, -std::numbers::pi / 4);
        QCOMPARE(limit.max, std::numbers::pi / 2);
        QVERIFY(std::abs(limit.minDegrees() + 45) < 1e-12);
        QVERIFY(std::abs(limit.maxDegrees() - 90) < 1e-12);
        QVERIFY(!limit.isFree());
        QVERIFY(AxisLimit::fromDegrees(-360, 360, &limit, &error));
        QVERIFY(limit.isFree());
        QVERIFY(AxisLimit::fromDegrees(30, 30, &limit, &error)); // a locked axis is valid
        QCOMPARE(limit.clamp(-1.0), degreesToRadians(30));
    }

    void clampProjectAndContains()
    {
        const AxisLimit limit{-0.5, 1.0};
        QVERIFY(limit.contains(-0.5));
        QVERIFY(limit.contains(1.0));
        QVERIFY(limit.contains(0.2));
        QVERIFY(!limit.contains(-0.5000001));
        QVERIFY(!limit.contains(1.0000001));
        QCOMPARE(limit.clamp(-3.0), -0.5);
        QCOMPARE(limit.clamp(3.0), 1.0);
        QCOMPARE(limit.clamp(0.25), 0.25);

        DofLimits limits;
        limits.axis[1] = limit;
        const Eigen::Vector3d a(10.0, 2.0, -10.0);
        QVERIFY(!limits.contains(a));
        QCOMPARE(limits.project(a), Eigen::Vector3d(10.0, 1.0, -10.0)); // x, z are free
        QVERIFY(limits.contains(limits.project(a)));
        QVERIFY(DofLimits().isFree());
        QVERIFY(!limits.isFree());
    }

    void validateRadians_data()
    {
        QTest::addColumn<int>("axis");
        QTest::addColumn<double>("min");
        QTest::addColumn<double>("max");
        QTest::addColumn<QString>("message");
        QTest::newRow("y min > max")
            << 1 << 1.0 << 0.0 << "axis y: min 57.2958 is greater than max 0 (degrees)";
        QTest::newRow("z NaN") << 2 << std::nan("") << 0.0
                               << "axis z: limit is not a finite number";
        QTest::newRow("x beyond") << 0 << -7.0 << 0.0
                                  << "axis x: limit [-401.07, 0] degrees is beyond ±360";
    }

    void validateRadians()
    {
        QFETCH(int, axis);
        QFETCH(double, min);
        QFETCH(double, max);
        QFETCH(QString, message);
        DofLimits limits;
        QVERIFY(limits.validate(nullptr));
        limits.axis[axis] = {min, max};
        std::string error;
        QVERIFY(!limits.validate(&error));
        QCOMPARE(QString::fromStdString(error), message);
    }
};

QTEST_APPLESS_MAIN(TestDofLimits)
#include "tst_doflimits.moc"
