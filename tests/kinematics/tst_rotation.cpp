#include "kinematics/rotation.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace marionette;

namespace {

// The seed paper's equation (2), row-vector form, as printed (rotation block only). With
// `fixTypo` entry (2,1) (row 2, column 1, 1-based) is SxSyCz − CxSz instead of the printed SxSyCz.
Eigen::Matrix3d paperEquation2(double x, double y, double z, bool fixTypo)
{
    const double Sx = std::sin(x), Cx = std::cos(x), Sy = std::sin(y), Cy = std::cos(y),
                 Sz = std::sin(z), Cz = std::cos(z);
    Eigen::Matrix3d m;
    m << Cy * Cz, Cy * Sz, -Sy,                                                           //
        fixTypo ? Sx * Sy * Cz - Cx * Sz : Sx * Sy * Cz, Sx * Sy * Sz + Cx * Cz, Sx * Cy, //
        Cx * Sy * Cz + Sx * Sz, Cx * Sy * Sz - Sx * Cz, Cx * Cy;
    return m;
}

double angle(std::mt19937_64 &rng)
{
    return std::uniform_real_distribution<double>(-std::numbers::pi, std::numbers::pi)(rng);
}

} // namespace

class TestRotation : public QObject
{
    Q_OBJECT

private slots:
    void elementaryRotationsFollowRightHandRule()
    {
        const double q = std::numbers::pi / 2;
        QVERIFY((rotationX(q) * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm() <
                1e-15);
        QVERIFY((rotationY(q) * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm() <
                1e-15);
        QVERIFY((rotationZ(q) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm() <
                1e-15);
    }

    void ballRotationIsTransposeOfPaperEquation2WithTypoFixed()
    {
        std::mt19937_64 rng(7);
        for (int i = 0; i < 1000; ++i) {
            const Eigen::Vector3d a(angle(rng), angle(rng), angle(rng));
            const Eigen::Matrix3d paper = paperEquation2(a.x(), a.y(), a.z(), true);
            QVERIFY2((ballRotation(a) - paper.transpose()).cwiseAbs().maxCoeff() < 1e-15,
                     qPrintable(QString::number(i)));
        }
    }

    void printedPaperEquation2IsNotARotation()
    {
        // The typo is real: as printed, the matrix is not orthonormal for general angles, and it
        // differs from ours exactly in that one entry.
        const Eigen::Vector3d a(0.3, -0.7, 1.1);
        const Eigen::Matrix3d printed = paperEquation2(a.x(), a.y(), a.z(), false);
        QVERIFY((printed * printed.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-2);
        Eigen::Matrix3d diff = ballRotation(a) - printed.transpose();
        QVERIFY(std::abs(diff(0, 1) + std::cos(a.x()) * std::sin(a.z())) < 1e-15);
        diff(0, 1) = 0;
        QVERIFY(diff.cwiseAbs().maxCoeff() < 1e-15);
    }

    void ballRotationIsRzRyRx()
    {
        std::mt19937_64 rng(11);
        for (int i = 0; i < 200; ++i) {
            const Eigen::Vector3d a(angle(rng), angle(rng), angle(rng));
            const Eigen::Matrix3d eigen = (Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) *
                                           Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
                                           Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()))
                                              .toRotationMatrix();
            QVERIFY((ballRotation(a) - eigen).cwiseAbs().maxCoeff() < 1e-15);
            QVERIFY((ballRotation(a) - rotationZ(a.z()) * rotationY(a.y()) * rotationX(a.x()))
                        .cwiseAbs()
                        .maxCoeff() < 1e-15);
        }
    }

    void ballRotationIsOrthonormalWithDeterminantOne()
    {
        std::mt19937_64 rng(13);
        for (int i = 0; i < 10000; ++i) {
            const Eigen::Vector3d a(angle(rng) * 4, angle(rng) * 4, angle(rng) * 4);
            const Eigen::Matrix3d r = ballRotation(a);
            QVERIFY((r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <
                    1e-14);
            QVERIFY(std::abs(r.determinant() - 1.0) < 1e-14);
        }
    }

    void axisAngleMatchesEigen()
    {
        std::mt19937_64 rng(17);
        std::normal_distribution<double> n;
        for (int i = 0; i < 200; ++i) {
            const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
            const double t = angle(rng);
            const Eigen::Matrix3d ref = Eigen::AngleAxisd(t, axis).toRotationMatrix();
            QVERIFY((axisAngleRotation(axis, t) - ref).cwiseAbs().maxCoeff() < 1e-15);
        }
    }

    void anglesFromRotationRoundTrip()
    {
        std::mt19937_64 rng(19);
        for (int i = 0; i < 1000; ++i) {
            const Eigen::Vector3d a(angle(rng), angle(rng) * 0.49, angle(rng));
            const Eigen::Vector3d back = ballAnglesFromRotation(ballRotation(a));
            QVERIFY2((back - a).cwiseAbs().maxCoeff() < 1e-12, qPrintable(QString::number(i)));
        }
    }

    void anglesFromRotationAtGimbalLock()
    {
        for (double y : {std::numbers::pi / 2, -std::numbers::pi / 2}) {
            const Eigen::Vector3d a(0.4, y, -1.3);
            const Eigen::Matrix3d r = ballRotation(a);
            const Eigen::Vector3d back = ballAnglesFromRotation(r);
            QCOMPARE(back.x(), 0.0);
            QVERIFY(std::abs(back.y() - y) < 1e-7);
            QVERIFY((ballRotation(back) - r).cwiseAbs().maxCoeff() < 1e-12);
        }
    }

    void degreeConversionIsExactAtFullTurns()
    {
        QCOMPARE(degreesToRadians(360.0), 2.0 * std::numbers::pi);
        QCOMPARE(degreesToRadians(-360.0), -2.0 * std::numbers::pi);
        QCOMPARE(degreesToRadians(180.0), std::numbers::pi);
        QCOMPARE(degreesToRadians(90.0), std::numbers::pi / 2);
        QVERIFY(std::abs(radiansToDegrees(degreesToRadians(37.5)) - 37.5) < 1e-13);
    }
};

QTEST_APPLESS_MAIN(TestRotation)
#include "tst_rotation.moc"
