#include "x3dhanimwriter.h"

#include "model/documentcontent.h"
#include "model/hanim/hanimtemplate.h"
#include "model/meshproperties.h"

#include "kinematics/pose.h"
#include "kinematics/rotation.h"

#include <Eigen/Geometry>
#include <QCoreApplication>
#include <QHash>
#include <QSet>
#include <QXmlStreamWriter>

#include <cmath>
#include <map>

namespace marionette {
namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(X3dFormat)
};

QString number(double x)
{
    return QString::number(x, 'g', 7);
}

QString vec3(const Eigen::Vector3d &v)
{
    return QStringLiteral("%1 %2 %3").arg(number(v.x()), number(v.y()), number(v.z()));
}

/// X3D SFRotation "x y z angle" of a rotation matrix.
QString rotation(const Eigen::Matrix3d &r)
{
    const Eigen::AngleAxisd aa(r);
    if (std::abs(aa.angle()) < 1e-12)
        return QStringLiteral("0 0 1 0");
    return QStringLiteral("%1 %2").arg(vec3(aa.axis()), number(aa.angle()));
}

/// DEF names are XML-safe identifiers, unique in the file.
class DefNames
{
public:
    QString make(const QString &base)
    {
        QString name;
        for (QChar c : base)
            name += (c.isLetterOrNumber() || c == QLatin1Char('_')) ? c : QLatin1Char('_');
        if (name.isEmpty() || name[0].isDigit())
            name.prepend(QLatin1Char('_'));
        QString unique = name;
        for (int k = 1; m_used.contains(unique); ++k)
            unique = QStringLiteral("%1_%2").arg(name).arg(k);
        m_used.insert(unique);
        return unique;
    }

private:
    QSet<QString> m_used;
};

struct JointInfo
{
    QString name; ///< the H-Anim name when it has one
    QString def;
    QString segment;
    QString segmentDef;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Matrix3d restWorld = Eigen::Matrix3d::Identity();
    std::vector<std::pair<int, float>> skin;                ///< (vertex, weight)
    std::vector<std::pair<QString, Eigen::Vector3d>> sites; ///< (name, position)
    std::vector<QString> siteDefs;
};

/// The template the rig came from (its LOA, segment and site names), else LOA 3 for names only.
HanimTemplate templateFor(const DocumentContent &content, int *loa)
{
    HanimTemplate t;
    QString error;
    *loa = -1;
    if (!content.hanimTemplate.isEmpty() &&
        HanimTemplate::load(content.hanimTemplate, &t, &error)) {
        *loa = t.loa;
        return t;
    }
    HanimTemplate::load(QStringLiteral("loa3"), &t, &error);
    return t;
}

void writeLimits(QXmlStreamWriter &x, const RigJoint &j, const Eigen::Matrix3d &restWorld)
{
    const double free = kFullTurnRad;
    if (j.type == JointType::Fixed) {
        x.writeAttribute(QStringLiteral("llimit"), QStringLiteral("0 0 0"));
        x.writeAttribute(QStringLiteral("ulimit"), QStringLiteral("0 0 0"));
        x.writeAttribute(QStringLiteral("stiffness"), QStringLiteral("1 1 1"));
        return;
    }
    Eigen::Matrix3d frame = restWorld;
    Eigen::Vector3d low, high;
    if (j.type == JointType::Hinge) {
        // The hinge angle is about `axis`: the limit frame turns X onto it; Y and Z are locked.
        const AxisLimit &a = j.limits.axis[0];
        if (a.isFree())
            return;
        frame = restWorld *
                Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), j.axis.normalized())
                    .toRotationMatrix();
        low = {a.min, 0, 0};
        high = {a.max, 0, 0};
    } else {
        if (j.limits.isFree())
            return; // empty limits: unconstrained
        for (int k = 0; k < 3; ++k) {
            const AxisLimit &a = j.limits.axis[k];
            low[k] = a.isFree() ? -free : a.min;
            high[k] = a.isFree() ? free : a.max;
        }
    }
    x.writeAttribute(QStringLiteral("llimit"), vec3(low));
    x.writeAttribute(QStringLiteral("ulimit"), vec3(high));
    if (!frame.isIdentity(1e-12))
        x.writeAttribute(QStringLiteral("limitOrientation"), rotation(frame));
}

class Writer
{
public:
    Writer(const DocumentContent &content, bool posed) : m_content(content), m_posed(posed) {}

    QByteArray write(QStringList *warnings);

private:
    void prepareJoints();
    void writeJoint(QXmlStreamWriter &x, int index);
    void writeSkin(QXmlStreamWriter &x);

    const DocumentContent &m_content;
    bool m_posed;
    std::vector<JointInfo> m_joints;
    DefNames m_defs;
    int m_loa = -1;
};

void Writer::prepareJoints()
{
    const Rig &rig = m_content.rig;
    const HanimTemplate hanim = templateFor(m_content, &m_loa);
    const std::vector<Eigen::Matrix4d> rest = rig.restWorldMatrices();
    QSet<QString> usedNames;
    m_joints.resize(rig.joints().size());
    for (int i = 0; i < rig.jointCount(); ++i) {
        const RigJoint &j = rig.joints()[i];
        JointInfo &info = m_joints[i];
        info.name =
            !j.hanimName.isEmpty() && !usedNames.contains(j.hanimName) ? j.hanimName : j.name;
        usedNames.insert(info.name);
        info.def = m_defs.make(QStringLiteral("hanim_") + info.name);
        info.centre = rest[i].topRightCorner<3, 1>();
        info.restWorld = rest[i].topLeftCorner<3, 3>();
        const int t = hanim.indexOf(j.hanimName);
        info.segment = t >= 0 && !hanim.joints[t].segment.isEmpty()
                           ? hanim.joints[t].segment
                           : info.name + QStringLiteral("_segment");
        info.segmentDef = m_defs.make(QStringLiteral("hanim_") + info.segment);
        if (t < 0)
            continue;
        // The template's sites on this joint's segment, moved with the joint and scaled by the
        // ratio of this rig's bone to the template's.
        const HanimTemplateJoint &tj = hanim.joints[t];
        double scale = 1.0;
        const int parent = rig.indexOf(j.parent);
        if (parent >= 0 && tj.parentIndex >= 0) {
            const double templateBone = (tj.center - hanim.joints[tj.parentIndex].center).norm();
            const double rigBone = (info.centre - rest[parent].topRightCorner<3, 1>()).norm();
            if (templateBone > 1e-9 && rigBone > 1e-9)
                scale = rigBone / templateBone;
        }
        for (const HanimTemplateSite &site : hanim.sites) {
            if (site.joint != j.hanimName)
                continue;
            info.sites.emplace_back(site.name, info.centre + scale * (site.position - tj.center));
            info.siteDefs.push_back(m_defs.make(QStringLiteral("hanim_") + site.name));
        }
    }
    // Skin weights per joint; each vertex's set normalised so it sums to 1.
    const auto weights = meshprops::weights(m_content.mesh);
    const int vertices = meshprops::sourceVertexCount(m_content.mesh);
    for (int v = 0; v < vertices && v < static_cast<int>(weights.size()); ++v) {
        const SkinInfluences &w = weights[v];
        float sum = 0;
        int used[4];
        int n = 0;
        for (int k = 0; k < w.count(); ++k) {
            const int index = rig.indexOf(w.joints[k]);
            if (index >= 0) {
                used[n++] = k;
                sum += w.weights[k];
            }
        }
        for (int k = 0; k < n && sum > 0; ++k)
            m_joints[rig.indexOf(w.joints[used[k]])].skin.emplace_back(v, w.weights[used[k]] / sum);
    }
}

void Writer::writeJoint(QXmlStreamWriter &x, int index)
{
    const RigJoint &j = m_content.rig.joints()[index];
    const JointInfo &info = m_joints[index];
    x.writeStartElement(QStringLiteral("HAnimJoint"));
    x.writeAttribute(QStringLiteral("DEF"), info.def);
    x.writeAttribute(QStringLiteral("name"), info.name);
    x.writeAttribute(QStringLiteral("containerField"),
                     j.parent.isValid() ? QStringLiteral("children") : QStringLiteral("skeleton"));
    x.writeAttribute(QStringLiteral("center"), vec3(info.centre));
    if (m_posed && !j.pose.isZero(0)) {
        // H-Anim joints have no rest rotation: the pose, applied in the joint's rest frame,
        // becomes Rw·R(pose)·Rwᵀ about the centre in the humanoid's frame.
        const Eigen::Matrix3d pose =
            jointLocalMatrix(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), j.type, j.axis,
                             j.pose)
                .topLeftCorner<3, 3>();
        x.writeAttribute(QStringLiteral("rotation"),
                         rotation(info.restWorld * pose * info.restWorld.transpose()));
    }
    writeLimits(x, j, info.restWorld);
    if (!info.skin.empty()) {
        QString indices, weights;
        indices.reserve(int(info.skin.size()) * 7);
        weights.reserve(int(info.skin.size()) * 9);
        for (const auto &[v, w] : info.skin) {
            indices += QString::number(v) + QLatin1Char(' ');
            weights += number(w) + QLatin1Char(' ');
        }
        indices.chop(1);
        weights.chop(1);
        x.writeAttribute(QStringLiteral("skinCoordIndex"), indices);
        x.writeAttribute(QStringLiteral("skinCoordWeight"), weights);
    }
    x.writeStartElement(QStringLiteral("HAnimSegment"));
    x.writeAttribute(QStringLiteral("DEF"), info.segmentDef);
    x.writeAttribute(QStringLiteral("name"), info.segment);
    x.writeAttribute(QStringLiteral("containerField"), QStringLiteral("children"));
    for (size_t s = 0; s < info.sites.size(); ++s) {
        x.writeStartElement(QStringLiteral("HAnimSite"));
        x.writeAttribute(QStringLiteral("DEF"), info.siteDefs[s]);
        x.writeAttribute(QStringLiteral("name"), info.sites[s].first);
        x.writeAttribute(QStringLiteral("containerField"), QStringLiteral("children"));
        x.writeAttribute(QStringLiteral("translation"), vec3(info.sites[s].second));
        x.writeEndElement();
    }
    x.writeEndElement(); // HAnimSegment
    for (JointId child : m_content.rig.children(j.id))
        writeJoint(x, m_content.rig.indexOf(child));
    x.writeEndElement(); // HAnimJoint
}

void Writer::writeSkin(QXmlStreamWriter &x)
{
    const Mesh &mesh = m_content.mesh;
    const int vertices = meshprops::sourceVertexCount(mesh);
    const auto source = meshprops::sourceVertex(mesh);
    const auto faceGroup = meshprops::faceGroup(mesh);
    QString points;
    points.reserve(vertices * 30);
    for (int v = 0; v < vertices; ++v) {
        const auto p = mesh.point(Mesh::VertexHandle(v));
        points += QStringLiteral("%1 %2 %3 ").arg(number(p[0]), number(p[1]), number(p[2]));
    }
    points.chop(1);
    const QString coordDef = m_defs.make(QStringLiteral("hanim_skin_coord"));
    x.writeStartElement(QStringLiteral("Coordinate"));
    x.writeAttribute(QStringLiteral("DEF"), coordDef);
    x.writeAttribute(QStringLiteral("containerField"), QStringLiteral("skinCoord"));
    x.writeAttribute(QStringLiteral("point"), points);
    x.writeEndElement();

    std::map<int, std::vector<int>> facesOfGroup;
    for (int f = 0; f < static_cast<int>(mesh.n_faces()); ++f)
        facesOfGroup[faceGroup.empty() ? 0 : faceGroup[f]].push_back(f);
    for (const auto &[group, faces] : facesOfGroup) {
        const MeshGroup *g =
            group >= 0 && group < int(m_content.groups.size()) ? &m_content.groups[group] : nullptr;
        const Material *m =
            g && g->materialIndex >= 0 && g->materialIndex < int(m_content.materials.size())
                ? &m_content.materials[g->materialIndex]
                : nullptr;
        x.writeStartElement(QStringLiteral("Shape"));
        x.writeAttribute(QStringLiteral("containerField"), QStringLiteral("skin"));
        x.writeStartElement(QStringLiteral("Appearance"));
        x.writeStartElement(QStringLiteral("Material"));
        const std::array<float, 4> diffuse = m ? m->diffuse : Material().diffuse;
        x.writeAttribute(QStringLiteral("diffuseColor"),
                         vec3(Eigen::Vector3d(diffuse[0], diffuse[1], diffuse[2])));
        if (m) {
            x.writeAttribute(QStringLiteral("specularColor"),
                             vec3(Eigen::Vector3d(m->specular[0], m->specular[1], m->specular[2])));
            x.writeAttribute(QStringLiteral("emissiveColor"),
                             vec3(Eigen::Vector3d(m->emissive[0], m->emissive[1], m->emissive[2])));
            x.writeAttribute(QStringLiteral("shininess"),
                             number(std::clamp(m->shininess / 128.0, 0.0, 1.0)));
            x.writeAttribute(QStringLiteral("transparency"),
                             number(std::clamp(1.0 - m->transparency, 0.0, 1.0)));
        }
        x.writeEndElement(); // Material
        x.writeEndElement(); // Appearance
        QString coordIndex;
        coordIndex.reserve(int(faces.size()) * 20);
        for (int f : faces) {
            for (auto v : mesh.fv_range(Mesh::FaceHandle(f))) {
                const int i = v.idx();
                coordIndex += QString::number(i >= vertices && !source.empty() ? source[i] : i);
                coordIndex += QLatin1Char(' ');
            }
            coordIndex += QStringLiteral("-1 ");
        }
        coordIndex.chop(1);
        x.writeStartElement(QStringLiteral("IndexedFaceSet"));
        x.writeAttribute(QStringLiteral("coordIndex"), coordIndex);
        x.writeAttribute(QStringLiteral("creaseAngle"), QStringLiteral("1.2"));
        x.writeAttribute(QStringLiteral("solid"), QStringLiteral("false"));
        x.writeStartElement(QStringLiteral("Coordinate"));
        x.writeAttribute(QStringLiteral("USE"), coordDef);
        x.writeEndElement();
        x.writeEndElement(); // IndexedFaceSet
        x.writeEndElement(); // Shape
    }
}

QByteArray Writer::write(QStringList *warnings)
{
    prepareJoints();
    QByteArray bytes;
    QXmlStreamWriter x(&bytes);
    x.setAutoFormatting(true);
    x.setAutoFormattingIndent(1);
    x.writeStartDocument();
    x.writeDTD(QStringLiteral("<!DOCTYPE X3D PUBLIC \"ISO//Web3D//DTD X3D 4.0//EN\" "
                              "\"https://www.web3d.org/specifications/x3d-4.0.dtd\">"));
    x.writeStartElement(QStringLiteral("X3D"));
    x.writeAttribute(QStringLiteral("profile"), QStringLiteral("Immersive"));
    x.writeAttribute(QStringLiteral("version"), QStringLiteral("4.0"));
    x.writeStartElement(QStringLiteral("head"));
    x.writeStartElement(QStringLiteral("component"));
    x.writeAttribute(QStringLiteral("name"), QStringLiteral("HAnim"));
    x.writeAttribute(QStringLiteral("level"), QStringLiteral("3"));
    x.writeEndElement();
    x.writeStartElement(QStringLiteral("meta"));
    x.writeAttribute(QStringLiteral("name"), QStringLiteral("generator"));
    x.writeAttribute(QStringLiteral("content"), QStringLiteral("Marionette"));
    x.writeEndElement();
    x.writeEndElement(); // head
    x.writeStartElement(QStringLiteral("Scene"));

    // A front view that frames the figure (points and joints), for viewers that open it.
    Eigen::AlignedBox3d box;
    for (auto v : m_content.mesh.vertices()) {
        const auto p = m_content.mesh.point(v);
        box.extend(Eigen::Vector3d(p[0], p[1], p[2]));
    }
    for (const JointInfo &j : m_joints)
        box.extend(j.centre);
    const double scale = m_content.unitsPerMetre > 0 ? 1.0 / m_content.unitsPerMetre : 1.0;
    if (!box.isEmpty()) {
        const Eigen::Vector3d centre = box.center() * scale;
        const double size = box.sizes().head<2>().maxCoeff() * scale;
        x.writeStartElement(QStringLiteral("Viewpoint"));
        x.writeAttribute(QStringLiteral("description"), QStringLiteral("Front"));
        x.writeAttribute(
            QStringLiteral("position"),
            vec3(centre + Eigen::Vector3d(0, 0, box.sizes().z() * scale / 2 + 1.4 * size)));
        x.writeAttribute(QStringLiteral("centerOfRotation"), vec3(centre));
        x.writeEndElement();
    }
    x.writeStartElement(QStringLiteral("NavigationInfo"));
    x.writeAttribute(QStringLiteral("type"), QStringLiteral("\"EXAMINE\" \"ANY\""));
    x.writeEndElement();

    x.writeStartElement(QStringLiteral("HAnimHumanoid"));
    x.writeAttribute(QStringLiteral("DEF"), m_defs.make(QStringLiteral("hanim_humanoid")));
    x.writeAttribute(QStringLiteral("name"), QStringLiteral("humanoid"));
    x.writeAttribute(QStringLiteral("version"), QStringLiteral("2.0"));
    x.writeAttribute(QStringLiteral("loa"), QString::number(m_loa));
    x.writeAttribute(QStringLiteral("skeletalConfiguration"), QStringLiteral("BASIC"));
    if (scale != 1.0)
        x.writeAttribute(QStringLiteral("scale"), vec3(Eigen::Vector3d::Constant(scale)));
    for (JointId root : m_content.rig.children(JointId{}))
        writeJoint(x, m_content.rig.indexOf(root));
    auto use = [&x](const char *element, const QString &def, const char *field) {
        x.writeStartElement(QLatin1String(element));
        x.writeAttribute(QStringLiteral("USE"), def);
        x.writeAttribute(QStringLiteral("containerField"), QLatin1String(field));
        x.writeEndElement();
    };
    for (const JointInfo &j : m_joints)
        use("HAnimJoint", j.def, "joints");
    for (const JointInfo &j : m_joints)
        use("HAnimSegment", j.segmentDef, "segments");
    for (const JointInfo &j : m_joints)
        for (const QString &def : j.siteDefs)
            use("HAnimSite", def, "sites");
    if (m_content.mesh.n_faces() > 0)
        writeSkin(x);
    x.writeEndElement(); // HAnimHumanoid
    x.writeEndElement(); // Scene
    x.writeEndElement(); // X3D
    x.writeEndDocument();
    Q_UNUSED(warnings); // the CLI and editor say what X3D does not hold (no keys)
    return bytes;
}

} // namespace

QByteArray writeX3dHanim(const DocumentContent &content, bool posed, QStringList *warnings)
{
    return Writer(content, posed).write(warnings);
}

} // namespace marionette
