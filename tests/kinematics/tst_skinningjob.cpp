#include "kinematics/skinningjob.h"
#include "kinematics/skinningkernel.h"

#include "allocationcounter.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <cstring>
#include <random>
#include <vector>

using namespace marionette;

namespace {

// Separate tightly packed arrays, as a renderer would keep them.
struct Mesh
{
    int influences = 4;
    std::vector<Eigen::Matrix4f> matrices;
    std::vector<std::uint16_t> indices; // influences per vertex
    std::vector<float> weights;         // influences per vertex
    std::vector<float> positions, normals;
    std::size_t count() const { return positions.size() / 3; }
};

Mesh randomMesh(std::mt19937_64 &rng, std::size_t vertices, int influences, int joints = 20)
{
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    Mesh m;
    m.influences = influences;
    for (int j = 0; j < joints; ++j) {
        Eigen::Affine3f t =
            Eigen::Translation3f(u(rng), u(rng), u(rng)) *
            Eigen::AngleAxisf(3 * u(rng), Eigen::Vector3f(u(rng), u(rng), 1).normalized());
        Eigen::Matrix4f mat = t.matrix();
        mat.row(3) << 9, 9, 9, 9; // row 3 must be ignored
        m.matrices.push_back(mat);
    }
    for (std::size_t v = 0; v < vertices; ++v) {
        float sum = 0;
        std::vector<float> w(influences);
        for (int k = 0; k < influences; ++k) {
            m.indices.push_back(static_cast<std::uint16_t>(rng() % joints));
            w[k] = 0.05f + (u(rng) + 1.0f);
            sum += w[k];
        }
        for (float x : w)
            m.weights.push_back(x / sum);
        for (int c = 0; c < 3; ++c) {
            m.positions.push_back(2 * u(rng));
            m.normals.push_back(u(rng));
        }
    }
    return m;
}

// Double precision reference: p' = Σ w_k · S_k · p, n' = Σ w_k · R_k · n.
void reference(const Mesh &m, std::vector<double> &pos, std::vector<double> &nrm)
{
    pos.assign(m.positions.size(), 0.0);
    nrm.assign(m.normals.size(), 0.0);
    for (std::size_t v = 0; v < m.count(); ++v) {
        const Eigen::Vector3d p(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);
        const Eigen::Vector3d n(m.normals[3 * v], m.normals[3 * v + 1], m.normals[3 * v + 2]);
        Eigen::Vector3d ps = Eigen::Vector3d::Zero(), ns = Eigen::Vector3d::Zero();
        for (int k = 0; k < m.influences; ++k) {
            const Eigen::Matrix4d s = m.matrices[m.indices[v * m.influences + k]].cast<double>();
            const double w = m.weights[v * m.influences + k];
            ps += w * (s.topLeftCorner<3, 3>() * p + s.topRightCorner<3, 1>());
            ns += w * (s.topLeftCorner<3, 3>() * n);
        }
        for (int c = 0; c < 3; ++c) {
            pos[3 * v + c] = ps[c];
            nrm[3 * v + c] = ns[c];
        }
    }
}

SkinningJob packedJob(const Mesh &m, std::vector<float> &outPos, std::vector<float> *outNrm)
{
    outPos.assign(m.positions.size(), -1234.0f);
    SkinningJob job;
    job.skinningMatrices = m.matrices;
    job.influences = m.influences;
    job.jointIndices = {m.indices.data(), m.count(), m.influences * sizeof(std::uint16_t)};
    job.weights = {m.weights.data(), m.count(), m.influences * sizeof(float)};
    job.inPositions = {m.positions.data(), m.count(), 3 * sizeof(float)};
    job.outPositions = {outPos.data(), m.count(), 3 * sizeof(float)};
    if (outNrm) {
        outNrm->assign(m.normals.size(), -1234.0f);
        job.inNormals = {m.normals.data(), m.count(), 3 * sizeof(float)};
        job.outNormals = {outNrm->data(), m.count(), 3 * sizeof(float)};
    }
    return job;
}

double maxError(const std::vector<float> &got, const std::vector<double> &ref)
{
    double e = 0;
    for (std::size_t i = 0; i < got.size(); ++i)
        e = std::max(e, std::abs(double(got[i]) - ref[i]));
    return e;
}

const char *kernelName(detail::SkinningKernel k)
{
    switch (k) {
    case detail::SkinningKernel::Scalar:
        return "scalar";
    case detail::SkinningKernel::Sse2:
        return "sse2";
    case detail::SkinningKernel::Avx2:
        return "avx2";
    case detail::SkinningKernel::Auto:
        break;
    }
    return "auto";
}

} // namespace

class TestSkinningJob : public QObject
{
    Q_OBJECT

private slots:
    void cleanup() { detail::setSkinningKernel(detail::SkinningKernel::Auto); }

    void matchesDoubleReference_data()
    {
        QTest::addColumn<int>("kernel");
        QTest::addColumn<int>("influences");
        for (auto k : {detail::SkinningKernel::Auto, detail::SkinningKernel::Scalar,
                       detail::SkinningKernel::Sse2, detail::SkinningKernel::Avx2}) {
            if (!detail::skinningKernelAvailable(k))
                continue;
            for (int n = 1; n <= 4; ++n)
                QTest::addRow("%s, %d influences", kernelName(k), n) << int(k) << n;
        }
    }

    void matchesDoubleReference()
    {
        QFETCH(int, kernel);
        QFETCH(int, influences);
        QVERIFY(detail::setSkinningKernel(detail::SkinningKernel(kernel)));
        std::mt19937_64 rng(influences);
        const Mesh m = randomMesh(rng, 5001, influences);
        std::vector<double> refPos, refNrm;
        reference(m, refPos, refNrm);

        std::vector<float> pos, nrm;
        SkinningJob job = packedJob(m, pos, &nrm);
        std::string error;
        QVERIFY2(job.validate(&error), error.c_str());
        QVERIFY(job.run());
        QVERIFY2(maxError(pos, refPos) < 2e-5, qPrintable(QString::number(maxError(pos, refPos))));
        QVERIFY2(maxError(nrm, refNrm) < 2e-5, qPrintable(QString::number(maxError(nrm, refNrm))));

        // Positions only: normals untouched.
        std::vector<float> posOnly;
        SkinningJob positionsJob = packedJob(m, posOnly, nullptr);
        QVERIFY(positionsJob.run());
        QCOMPARE(posOnly, pos);
    }

    void stridedInterleavedBuffers()
    {
        // One interleaved input record and one output record per vertex, with a guard word in
        // the output that the job must not touch (it writes exactly 3 floats per attribute).
        struct In
        {
            float position[3];
            float normal[3];
            float weights[4];
            std::uint16_t joints[4];
            float pad;
        };
        struct Out
        {
            float position[3];
            float guard1;
            float normal[3];
            float guard2;
        };
        std::mt19937_64 rng(77);
        for (auto k : {detail::SkinningKernel::Scalar, detail::SkinningKernel::Sse2,
                       detail::SkinningKernel::Avx2}) {
            if (!detail::setSkinningKernel(k))
                continue;
            const Mesh m = randomMesh(rng, 999, 3);
            std::vector<In> in(m.count());
            for (std::size_t v = 0; v < m.count(); ++v) {
                std::memcpy(in[v].position, &m.positions[3 * v], 12);
                std::memcpy(in[v].normal, &m.normals[3 * v], 12);
                std::memcpy(in[v].weights, &m.weights[3 * v], 12);
                std::memcpy(in[v].joints, &m.indices[3 * v], 6);
            }
            std::vector<Out> out(m.count(), Out{{0, 0, 0}, 42.0f, {0, 0, 0}, 43.0f});
            SkinningJob job;
            job.skinningMatrices = m.matrices;
            job.influences = 3;
            job.jointIndices = {in[0].joints, in.size(), sizeof(In)};
            job.weights = {in[0].weights, in.size(), sizeof(In)};
            job.inPositions = {in[0].position, in.size(), sizeof(In)};
            job.inNormals = {in[0].normal, in.size(), sizeof(In)};
            job.outPositions = {out[0].position, out.size(), sizeof(Out)};
            job.outNormals = {out[0].normal, out.size(), sizeof(Out)};
            std::string error;
            QVERIFY2(job.run(), (job.validate(&error), error.c_str()));
            std::vector<double> refPos, refNrm;
            reference(m, refPos, refNrm);
            for (std::size_t v = 0; v < out.size(); ++v) {
                for (int c = 0; c < 3; ++c) {
                    QVERIFY(std::abs(out[v].position[c] - refPos[3 * v + c]) < 2e-5);
                    QVERIFY(std::abs(out[v].normal[c] - refNrm[3 * v + c]) < 2e-5);
                }
                QCOMPARE(out[v].guard1, 42.0f);
                QCOMPARE(out[v].guard2, 43.0f);
            }
        }
    }

    void threadedEqualsSingleThreaded()
    {
        std::mt19937_64 rng(5);
        const Mesh m = randomMesh(rng, 200003, 4, 71);
        std::vector<float> pos1, nrm1, pos2, nrm2;
        SkinningJob single = packedJob(m, pos1, &nrm1);
        QVERIFY(single.run());
        for (int threads : {0, 2, 3, 7}) {
            SkinningJob threaded = packedJob(m, pos2, &nrm2);
            QVERIFY(runSkinningThreaded(threaded, threads));
            QCOMPARE(pos2, pos1); // same kernel on the same vertices: bit for bit
            QCOMPARE(nrm2, nrm1);
        }
        // Small meshes fall back to one thread and still get skinned.
        const Mesh small = randomMesh(rng, 10, 2);
        SkinningJob smallJob = packedJob(small, pos2, &nrm2);
        QVERIFY(runSkinningThreaded(smallJob, 4));
        std::vector<double> refPos, refNrm;
        reference(small, refPos, refNrm);
        QVERIFY(maxError(pos2, refPos) < 2e-5);
    }

    void outOfRangeJointIndexIsClamped_data()
    {
        QTest::addColumn<int>("kernel");
        QTest::addColumn<int>("influences");
        for (auto k : {detail::SkinningKernel::Scalar, detail::SkinningKernel::Sse2,
                       detail::SkinningKernel::Avx2}) {
            if (!detail::skinningKernelAvailable(k))
                continue;
            for (int n : {1, 4})
                QTest::addRow("%s, %d influences", kernelName(k), n) << int(k) << n;
        }
    }

    void outOfRangeJointIndexIsClamped()
    {
        // Documented behaviour: an index past the last matrix reads the last matrix, never
        // memory beyond the span.
        QFETCH(int, kernel);
        QFETCH(int, influences);
        QVERIFY(detail::setSkinningKernel(detail::SkinningKernel(kernel)));
        std::mt19937_64 rng(9);
        Mesh m = randomMesh(rng, 4, influences, 3);
        Mesh clampedRef = m;
        for (std::size_t i = 0; i < m.indices.size(); ++i) {
            const std::uint16_t bad[] = {3, 60000, 65535, 2, 0};
            m.indices[i] = bad[i % 5];
            clampedRef.indices[i] = std::min<std::uint16_t>(m.indices[i], 2);
        }
        std::vector<double> refPos, refNrm;
        reference(clampedRef, refPos, refNrm);
        std::vector<float> pos;
        SkinningJob job = packedJob(m, pos, nullptr);
        QVERIFY(job.run());
        QVERIFY(maxError(pos, refPos) < 2e-5);
    }

    void invalidInputs_data()
    {
        QTest::addColumn<int>("variant");
        QTest::addColumn<QString>("message");
        QTest::newRow("0 influences") << 0 << "SkinningJob: influences must be 1 to 4";
        QTest::newRow("5 influences") << 1 << "SkinningJob: influences must be 1 to 4";
        QTest::newRow("no matrices") << 2 << "SkinningJob: no skinning matrices";
        QTest::newRow("output too short")
            << 3 << "SkinningJob: outPositions must match inPositions (3 floats per vertex)";
        QTest::newRow("indices too short")
            << 4 << "SkinningJob: jointIndices needs `influences` uint16 per vertex";
        QTest::newRow("weight stride too small")
            << 5 << "SkinningJob: weights needs `influences` floats per vertex";
        QTest::newRow("misaligned positions")
            << 6 << "SkinningJob: inPositions needs 3 floats per vertex, float-aligned";
        QTest::newRow("normals in without out")
            << 7 << "SkinningJob: outNormals must be empty or match inPositions";
        QTest::newRow("null position data")
            << 8 << "SkinningJob: inPositions needs 3 floats per vertex, float-aligned";
        QTest::newRow("position stride too small")
            << 9 << "SkinningJob: outPositions must match inPositions (3 floats per vertex)";
    }

    void invalidInputs()
    {
        QFETCH(int, variant);
        QFETCH(QString, message);
        std::mt19937_64 rng(3);
        const Mesh m = randomMesh(rng, 8, 4);
        std::vector<float> pos, nrm;
        SkinningJob job = packedJob(m, pos, &nrm);
        QVERIFY(job.validate());
        std::vector<unsigned char> raw(200);
        switch (variant) {
        case 0:
            job.influences = 0;
            break;
        case 1:
            job.influences = 5;
            break;
        case 2:
            job.skinningMatrices = {};
            break;
        case 3:
            job.outPositions.count = 7;
            break;
        case 4:
            job.jointIndices.count = 7;
            break;
        case 5:
            job.weights.strideBytes = 12;
            break;
        case 6:
            job.inPositions.data = reinterpret_cast<const float *>(raw.data() + 1);
            break;
        case 7:
            job.outNormals = {};
            break;
        case 8:
            job.inPositions.data = nullptr;
            break;
        case 9:
            job.outPositions.strideBytes = 8;
            break;
        }
        std::string error;
        QVERIFY(!job.validate(&error));
        QCOMPARE(QString::fromStdString(error), message);
        QVERIFY(!job.run());
        QVERIFY(!runSkinningThreaded(job));
        for (float p : pos)
            QCOMPARE(p, -1234.0f); // nothing written
    }

    void runDoesNotAllocate()
    {
        std::mt19937_64 rng(4);
        const Mesh m = randomMesh(rng, 1000, 4);
        std::vector<float> pos, nrm;
        SkinningJob job = packedJob(m, pos, &nrm);
        job.run(); // first run initialises the CPU dispatch
        QCOMPARE(testsupport::allocationsDuring([&] { QVERIFY(job.run()); }), 0L);
    }
};

QTEST_APPLESS_MAIN(TestSkinningJob)
#include "tst_skinningjob.moc"
