#include "kinematics/batchsincos.h"

#include <QtTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

using namespace marionette;

namespace {

struct Errors
{
    double sin = 0.0, cos = 0.0;
};

Errors maxErrors(const std::vector<double> &x)
{
    std::vector<double> s(x.size()), c(x.size());
    batchSinCos(x, s, c);
    Errors e;
    for (std::size_t i = 0; i < x.size(); ++i) {
        e.sin = std::max(e.sin, std::abs(s[i] - std::sin(x[i])));
        e.cos = std::max(e.cos, std::abs(c[i] - std::cos(x[i])));
    }
    return e;
}

} // namespace

class TestBatchSinCos : public QObject
{
    Q_OBJECT

private slots:
    void accurateOverWideRange_data()
    {
        QTest::addColumn<double>("range");
        QTest::newRow("pose angles, ±4π") << 4 * std::numbers::pi;
        QTest::newRow("±1000") << 1000.0;
        QTest::newRow("±1e5 (vector path limit)") << kBatchSinCosRange;
        QTest::newRow("±1e7 (scalar fallback)") << 1e7;
    }

    void accurateOverWideRange()
    {
        QFETCH(double, range);
        std::mt19937_64 rng(42);
        std::uniform_real_distribution<double> u(-range, range);
        std::vector<double> x(200003); // not a multiple of 4: exercises the tail
        for (double &v : x)
            v = u(rng);
        const Errors e = maxErrors(x);
        QVERIFY2(e.sin <= 2e-15, qPrintable(QString::number(e.sin)));
        QVERIFY2(e.cos <= 2e-15, qPrintable(QString::number(e.cos)));
    }

    void accurateNearQuadrantBoundaries()
    {
        // Multiples of π/4 and π/2 (±a few ulps) are where reduction and quadrant choice fail.
        std::vector<double> x;
        for (int k = -400; k <= 400; ++k) {
            const double b = k * std::numbers::pi / 4;
            double v = b;
            for (int step = 0; step < 4; ++step)
                v = std::nextafter(v, -1e300);
            for (int step = 0; step < 9; ++step) {
                x.push_back(v);
                v = std::nextafter(v, 1e300);
            }
        }
        const Errors e = maxErrors(x);
        QVERIFY2(e.sin <= 2e-15, qPrintable(QString::number(e.sin)));
        QVERIFY2(e.cos <= 2e-15, qPrintable(QString::number(e.cos)));
    }

    void specialValues()
    {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        const std::vector<double> x = {0.0, -0.0, 1e-300, -1e-300, 1e-8, nan, inf, -inf, 1e300};
        std::vector<double> s(x.size()), c(x.size());
        batchSinCos(x, s, c);
        QCOMPARE(s[0], 0.0);
        QCOMPARE(c[0], 1.0);
        QCOMPARE(c[1], 1.0);
        QCOMPARE(s[2], 1e-300); // sin x = x for tiny x
        QCOMPARE(s[3], -1e-300);
        QCOMPARE(s[4], std::sin(1e-8));
        QVERIFY(std::isnan(s[5]) && std::isnan(c[5]));
        QVERIFY(std::isnan(s[6]) && std::isnan(c[6]));
        QVERIFY(std::isnan(s[7]) && std::isnan(c[7]));
        QCOMPARE(s[8], std::sin(1e300)); // beyond the vector range: exactly the scalar answer
        QCOMPARE(c[8], std::cos(1e300));
    }

    void everyLengthAndNoWriteBeyondEnd()
    {
        for (std::size_t n = 0; n <= 13; ++n) {
            std::vector<double> x(n), s(n + 1, 77.0), c(n + 1, 77.0);
            for (std::size_t i = 0; i < n; ++i)
                x[i] = 0.5 + 1.7 * double(i);
            batchSinCos(x.data(), s.data(), c.data(), n);
            for (std::size_t i = 0; i < n; ++i) {
                QVERIFY(std::abs(s[i] - std::sin(x[i])) <= 2e-15);
                QVERIFY(std::abs(c[i] - std::cos(x[i])) <= 2e-15);
            }
            QCOMPARE(s[n], 77.0);
            QCOMPARE(c[n], 77.0);
        }
    }
};

QTEST_APPLESS_MAIN(TestBatchSinCos)
#include "tst_batchsincos.moc"
