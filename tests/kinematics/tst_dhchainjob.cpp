#include "kinematics/dhchainjob.h"

#include "allocationcounter.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

using namespace marionette;

namespace {

Eigen::Matrix4d rz(double t)
{
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return m;
}

Eigen::Matrix4d rx(double t)
{
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = Eigen::AngleAxisd(t, Eigen::Vector3d::UnitX()).toRotationMatrix();
    return m;
}

Eigen::Matrix4d translation(double x, double y, double z)
{
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topRightCorner<3, 1>() = Eigen::Vector3d(x, y, z);
    return m;
}

double maxDiff(const Eigen::Matrix4d &a, const Eigen::Matrix4d &b)
{
    return (a - b).cwiseAbs().maxCoeff();
}

std::vector<DhLink> randomLinks(std::mt19937_64 &rng, int n)
{
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi),
        len(-0.5, 0.5);
    std::vector<DhLink> links(n);
    for (DhLink &l : links) {
        l.theta = angle(rng);
        l.d = len(rng);
        l.a = len(rng);
        l.alpha = angle(rng);
        l.type = rng() % 3 == 0 ? DhJointType::Prismatic : DhJointType::Revolute;
    }
    return links;
}

} // namespace

class TestDhChainJob : public QObject
{
    Q_OBJECT

private slots:
    void singleLinkIsThePapersMatrix()
    {
        std::mt19937_64 rng(1);
        std::uniform_real_distribution<double> angle(-4, 4), len(-2, 2);
        for (int i = 0; i < 500; ++i) {
            const double th = angle(rng), d = len(rng), a = len(rng), al = angle(rng);
            const Eigen::Matrix4d m = dhMatrix(th, d, a, al);
            const double Ct = std::cos(th), St = std::sin(th), Ca = std::cos(al), Sa = std::sin(al);
            // Entry by entry as printed in the paper (section 4.1).
            QCOMPARE(m(0, 0), Ct);
            QCOMPARE(m(0, 1), -St * Ca);
            QCOMPARE(m(0, 2), St * Sa);
            QCOMPARE(m(0, 3), a * Ct);
            QCOMPARE(m(1, 0), St);
            QCOMPARE(m(1, 1), Ct * Ca);
            QCOMPARE(m(1, 2), -Ct * Sa);
            QCOMPARE(m(1, 3), a * St);
            QCOMPARE(m(2, 0), 0.0);
            QCOMPARE(m(2, 1), Sa);
            QCOMPARE(m(2, 2), Ca);
            QCOMPARE(m(2, 3), d);
            QCOMPARE(m.row(3), Eigen::RowVector4d(0, 0, 0, 1));
            // And it is Rot_z(θ)·Trans_z(d)·Trans_x(a)·Rot_x(α).
            QVERIFY(maxDiff(m, rz(th) * translation(0, 0, d) * translation(a, 0, 0) * rx(al)) <
                    1e-14);
        }
    }

    void jointValueAddsToThetaOrD()
    {
        DhLink l{0.3, 0.2, 0.5, -0.4, DhJointType::Revolute};
        QVERIFY(maxDiff(l.matrix(0.25), dhMatrix(0.55, 0.2, 0.5, -0.4)) < 1e-15);
        l.type = DhJointType::Prismatic;
        QVERIFY(maxDiff(l.matrix(0.25), dhMatrix(0.3, 0.45, 0.5, -0.4)) < 1e-15);
        QCOMPARE(dhJointTypeName(DhJointType::Prismatic), std::string_view("prismatic"));
        QCOMPARE(int(*dhJointTypeFromName("revolute")), int(DhJointType::Revolute));
        QVERIFY(!dhJointTypeFromName("ball"));
    }

    void planarTwoLinkArm()
    {
        // Hand-derived: two revolute links of lengths l1, l2 in the xy plane put the tip at
        // (l1·cos q1 + l2·cos(q1 + q2), l1·sin q1 + l2·sin(q1 + q2), 0).
        const double l1 = 0.4, l2 = 0.3, q1 = 0.7, q2 = -1.2;
        const std::vector<DhLink> links = {{0, 0, l1, 0, DhJointType::Revolute},
                                           {0, 0, l2, 0, DhJointType::Revolute}};
        const std::vector<double> q = {q1, q2};
        Eigen::Matrix4d t;
        DhChainJob job;
        job.links = links;
        job.q = q;
        job.transform = &t;
        QVERIFY(job.run());
        QVERIFY(std::abs(t(0, 3) - (l1 * std::cos(q1) + l2 * std::cos(q1 + q2))) < 1e-15);
        QVERIFY(std::abs(t(1, 3) - (l1 * std::sin(q1) + l2 * std::sin(q1 + q2))) < 1e-15);
        QVERIFY(std::abs(t(2, 3)) < 1e-15);
        QVERIFY(std::abs(t(0, 0) - std::cos(q1 + q2)) < 1e-15);
    }

    void chainIsProductOfLinks()
    {
        std::mt19937_64 rng(2);
        for (int n : {1, 5, 31, 32, 33, 70}) {
            const std::vector<DhLink> links = randomLinks(rng, n);
            std::vector<double> q(n);
            for (double &v : q)
                v = std::uniform_real_distribution<double>(-3, 3)(rng);
            std::vector<Eigen::Matrix4d> a(n), cumulative(n);
            Eigen::Matrix4d t;
            DhChainJob job;
            job.links = links;
            job.q = q;
            job.linkMatrices = a;
            job.cumulative = cumulative;
            job.transform = &t;
            QVERIFY(job.run());
            Eigen::Matrix4d ref = Eigen::Matrix4d::Identity();
            for (int i = 0; i < n; ++i) {
                QVERIFY(maxDiff(a[i], links[i].matrix(q[i])) < 1e-14);
                ref = ref * links[i].matrix(q[i]);
                QVERIFY(maxDiff(cumulative[i], ref) < 1e-12);
            }
            QVERIFY(maxDiff(t, ref) < 1e-12);
        }
    }

    void emptyQMeansZeroAndEmptyChainIsIdentity()
    {
        std::mt19937_64 rng(3);
        const std::vector<DhLink> links = randomLinks(rng, 4);
        Eigen::Matrix4d t;
        DhChainJob job;
        job.links = links;
        job.transform = &t;
        QVERIFY(job.run());
        Eigen::Matrix4d ref = Eigen::Matrix4d::Identity();
        for (const DhLink &l : links)
            ref = ref * l.matrix();
        QVERIFY(maxDiff(t, ref) < 1e-14);
        job.links = {};
        QVERIFY(job.run());
        QCOMPARE(t, Eigen::Matrix4d::Identity().eval());
    }

    void invalidInputs_data()
    {
        QTest::addColumn<int>("variant");
        QTest::addColumn<QString>("message");
        QTest::newRow("q too short")
            << 0 << "DhChainJob: q must be empty or hold one value per link";
        QTest::newRow("linkMatrices too short")
            << 1 << "DhChainJob: linkMatrices must be empty or hold one matrix per link";
        QTest::newRow("cumulative too long")
            << 2 << "DhChainJob: cumulative must be empty or hold one matrix per link";
        QTest::newRow("no output") << 3 << "DhChainJob: no output";
        QTest::newRow("NaN parameter") << 4 << "DhChainJob: a link parameter is not finite";
    }

    void invalidInputs()
    {
        QFETCH(int, variant);
        QFETCH(QString, message);
        std::mt19937_64 rng(4);
        std::vector<DhLink> links = randomLinks(rng, 3);
        std::vector<double> q(3, 0.1);
        std::vector<Eigen::Matrix4d> a(4);
        Eigen::Matrix4d t = Eigen::Matrix4d::Constant(5.0);
        DhChainJob job;
        job.links = links;
        job.q = q;
        job.transform = &t;
        QVERIFY(job.validate());
        switch (variant) {
        case 0:
            job.q = std::span(q).first(2);
            break;
        case 1:
            job.linkMatrices = std::span(a).first(2);
            break;
        case 2:
            job.cumulative = a;
            break;
        case 3:
            job.transform = nullptr;
            break;
        case 4:
            links[1].alpha = std::numeric_limits<double>::quiet_NaN();
            break;
        }
        std::string error;
        QVERIFY(!job.validate(&error));
        QCOMPARE(QString::fromStdString(error), message);
        QVERIFY(!job.run());
        QCOMPARE(t, Eigen::Matrix4d::Constant(5.0).eval());
    }

    void runDoesNotAllocate()
    {
        std::mt19937_64 rng(5);
        const std::vector<DhLink> links = randomLinks(rng, 42);
        const std::vector<double> q(42, 0.3);
        Eigen::Matrix4d t;
        DhChainJob job;
        job.links = links;
        job.q = q;
        job.transform = &t;
        QCOMPARE(testsupport::allocationsDuring([&] { QVERIFY(job.run()); }), 0L);
    }
};

QTEST_APPLESS_MAIN(TestDhChainJob)
#include "tst_dhchainjob.moc"
