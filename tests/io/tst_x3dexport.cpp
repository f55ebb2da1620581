// X3D H-Anim export of the sample humanoid and of rigs without a template: well-formed XML, an
// HAnimHumanoid with skeletalConfiguration BASIC and the template's LOA, each joint defined once
// under its H-Anim name with its centre and limits, a segment per joint, the template's sites,
// and skin weights that sum to 1 for every skinned vertex (and only for those).
#include "gltftestutil.h"

#include "model/hanim/samplehumanoid.h"

#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <map>

using namespace marionette;
using namespace gltftest;

namespace {

struct Parsed
{
    QString error;
    QXmlStreamAttributes humanoid;
    std::map<QString, QXmlStreamAttributes> joints; ///< defined joints by name
    int jointDefinitions = 0;
    int jointUses = 0;
    int segments = 0;
    int sites = 0;
    std::map<int, double> weightSum; ///< per skin vertex
    int skinPoints = 0;
};

Parsed parse(const QByteArray &bytes)
{
    Parsed p;
    QXmlStreamReader x(bytes);
    while (!x.atEnd()) {
        if (x.readNext() != QXmlStreamReader::StartElement)
            continue;
        const QXmlStreamAttributes a = x.attributes();
        const QStringView name = x.name();
        if (name == QLatin1String("HAnimHumanoid"))
            p.humanoid = a;
        if (name == QLatin1String("HAnimJoint")) {
            if (a.hasAttribute("USE")) {
                ++p.jointUses;
                continue;
            }
            ++p.jointDefinitions;
            p.joints[a.value("name").toString()] = a;
            const QStringList indices =
                a.value("skinCoordIndex").toString().split(' ', Qt::SkipEmptyParts);
            const QStringList weights =
                a.value("skinCoordWeight").toString().split(' ', Qt::SkipEmptyParts);
            if (indices.size() != weights.size())
                p.error = QStringLiteral("skinCoordIndex and skinCoordWeight differ in length");
            for (qsizetype i = 0; i < indices.size(); ++i)
                p.weightSum[indices[i].toInt()] += weights[i].toDouble();
        }
        if (name == QLatin1String("HAnimSegment") && !a.hasAttribute("USE"))
            ++p.segments;
        if (name == QLatin1String("HAnimSite") && !a.hasAttribute("USE"))
            ++p.sites;
        if (name == QLatin1String("Coordinate") &&
            a.value("containerField") == QLatin1String("skinCoord"))
            p.skinPoints =
                int(a.value("point").toString().split(' ', Qt::SkipEmptyParts).size() / 3);
    }
    if (x.hasError())
        p.error = x.errorString();
    return p;
}

QByteArray exportX3d(const DocumentContent &c, bool posed = false)
{
    QTemporaryDir dir;
    WriteOptions options;
    options.posed = posed;
    IoError error;
    if (!FormatRegistry::writeFile(dir.filePath("h.x3d"), c, options, &error, nullptr))
        qFatal("%s", qPrintable(error.message()));
    QFile f(dir.filePath("h.x3d"));
    f.open(QIODevice::ReadOnly);
    return f.readAll();
}

} // namespace

class TestX3dExport : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void sampleHumanoid()
    {
        const DocumentContent c = makeSampleHumanoid();
        QVERIFY(!c.rig.isEmpty());
        const QByteArray bytes = exportX3d(c);
        // MARIONETTE_X3D_OUT=FILE keeps the file (docs/images/x3d-view3dscene.png is rendered
        // from it by view3dscene, see docs/interchange.md).
        if (const QString out = qEnvironmentVariable("MARIONETTE_X3D_OUT"); !out.isEmpty()) {
            // The posed figure: the viewer's own H-Anim skinning must bend the mesh.
            DocumentContent posed = c;
            std::vector<RigJoint> joints = posed.rig.joints();
            for (RigJoint &j : joints) {
                if (j.hanimName == QLatin1String("l_shoulder"))
                    j.pose = {0, 0, 1.2};
                if (j.hanimName == QLatin1String("r_elbow"))
                    j.pose = {-1.4, 0, 0};
                if (j.hanimName == QLatin1String("r_hip"))
                    j.pose = {-0.6, 0, 0};
            }
            posed.rig.setJoints(joints);
            QFile f(out);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(exportX3d(posed, true));
        }
        const Parsed p = parse(bytes);
        QVERIFY2(p.error.isEmpty(), qPrintable(p.error));
        QCOMPARE(p.humanoid.value("skeletalConfiguration").toString(), QStringLiteral("BASIC"));
        QCOMPARE(p.humanoid.value("loa").toString(), QStringLiteral("1"));
        // Each joint once (and once more by USE in the humanoid's joints field), H-Anim names.
        QCOMPARE(p.jointDefinitions, c.rig.jointCount());
        QCOMPARE(int(p.joints.size()), c.rig.jointCount());
        QCOMPARE(p.jointUses, c.rig.jointCount());
        QCOMPARE(p.segments, c.rig.jointCount());
        QVERIFY(p.sites >= 3); // the LOA 1 template's head and hand tips at least
        const std::vector<Eigen::Vector3d> centres = c.rig.restWorldPositions();
        for (int i = 0; i < c.rig.jointCount(); ++i) {
            const RigJoint &j = c.rig.joints()[i];
            QVERIFY2(p.joints.count(j.hanimName), qPrintable(j.hanimName));
            const QStringList centre =
                p.joints.at(j.hanimName).value("center").toString().split(' ');
            QCOMPARE(centre.size(), 3);
            for (int k = 0; k < 3; ++k)
                QVERIFY(std::abs(centre[k].toDouble() - centres[i][k]) < 1e-6);
        }
        // The knee is a hinge 0..130° about X: llimit/ulimit in radians about its axis.
        const RigJoint *knee = c.rig.joint(c.rig.findByHanimName(u"l_knee"));
        QVERIFY(knee && knee->type == JointType::Hinge);
        const QStringList low = p.joints.at("l_knee").value("llimit").toString().split(' ');
        const QStringList high = p.joints.at("l_knee").value("ulimit").toString().split(' ');
        QCOMPARE(low.size(), 3);
        QVERIFY(std::abs(low[0].toDouble() - knee->limits.axis[0].min) < 1e-6);
        QVERIFY(std::abs(high[0].toDouble() - knee->limits.axis[0].max) < 1e-6);
        QCOMPARE(high[1].toDouble(), 0.0);
        // Every skinned vertex: weights summing to 1; no unskinned vertex listed.
        const auto weights = meshprops::weights(c.mesh);
        const int vertices = meshprops::sourceVertexCount(c.mesh);
        QCOMPARE(p.skinPoints, vertices);
        int skinned = 0;
        for (int v = 0; v < vertices; ++v) {
            if (weights[v].isEmpty()) {
                QVERIFY(!p.weightSum.count(v));
                continue;
            }
            ++skinned;
            QVERIFY2(p.weightSum.count(v) && std::abs(p.weightSum.at(v) - 1.0) < 1e-5,
                     qPrintable(QString::number(v)));
        }
        QCOMPARE(int(p.weightSum.size()), skinned);
    }

    void rigWithoutTemplateAndCurrentPose()
    {
        DocumentContent c = makeTube(8, 4, 5, 2);
        std::vector<RigJoint> joints = c.rig.joints();
        joints[1].pose = {0.4, 0, 0};
        joints[2].type = JointType::Fixed;
        c.rig.setJoints(joints);
        const QByteArray bytes = exportX3d(c, true);
        const Parsed p = parse(bytes);
        QVERIFY2(p.error.isEmpty(), qPrintable(p.error));
        QCOMPARE(p.humanoid.value("loa").toString(), QStringLiteral("-1"));
        QCOMPARE(p.jointDefinitions, 5);
        QVERIFY(p.joints.at("joint_1").hasAttribute("rotation"));
        QCOMPARE(p.joints.at("joint_2").value("stiffness").toString(), QStringLiteral("1 1 1"));
        QVERIFY(!p.joints.at("joint_0").hasAttribute("rotation"));
        for (const auto &[v, sum] : p.weightSum)
            QVERIFY(std::abs(sum - 1.0) < 1e-5);
    }
};

QTEST_GUILESS_MAIN(TestX3dExport)
#include "tst_x3dexport.moc"
