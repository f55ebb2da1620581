#include "gltfreader.h"

#include "gltfjson.h"
#include "gltfnodes.h"
#include "gltfprojectimport.h"
#include "gltfsceneimport.h"
#include "tinygltf.h"

#include "model/documentcontent.h"
#include "model/io/ms3dfile.h"
#include "model/meshproperties.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <cmath>
#include <cstring>

namespace marionette {
namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(GltfFormat)
};

// JSON nested deeper than this is refused before any parser sees it (tinygltf converts extras
// recursively; no real file nests more than a dozen levels).
constexpr int kMaxJsonDepth = 64;
// Files and buffers above this are refused (tinygltf counts lengths in 32 bits).
constexpr qint64 kMaxBytes = qint64(2000) * 1024 * 1024;

std::uint32_t u32(const char *p)
{
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

/// Deepest nesting of arrays and objects in JSON text (strings skipped), or -1 past `limit`.
int jsonDepth(const char *text, std::size_t size, int limit)
{
    int depth = 0, deepest = 0;
    bool inString = false;
    for (std::size_t i = 0; i < size; ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > limit)
                return -1;
            deepest = std::max(deepest, depth);
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return deepest;
}

/// The GLB container's JSON chunk, after checking the header and chunk lengths (glTF 2.0 §4.4).
bool glbJson(const QByteArray &bytes, QByteArray *json, QString *problem)
{
    if (bytes.size() < 20) {
        *problem =
            Text::tr("the file is truncated: %1 bytes, a GLB header needs 20").arg(bytes.size());
        return false;
    }
    const char *p = bytes.constData();
    const std::uint32_t version = u32(p + 4), length = u32(p + 8);
    if (version != 2) {
        *problem = Text::tr("GLB version %1; only glTF 2.0 is supported").arg(version);
        return false;
    }
    if (length > std::uint64_t(bytes.size())) {
        *problem = Text::tr("the file is truncated: its header says %1 bytes, it has %2")
                       .arg(length)
                       .arg(bytes.size());
        return false;
    }
    const std::uint32_t jsonLength = u32(p + 12), jsonType = u32(p + 16);
    if (jsonType != 0x4E4F534A || std::uint64_t(jsonLength) + 20 > length) {
        *problem = Text::tr("the GLB's first chunk is not a JSON chunk that fits in the file");
        return false;
    }
    const std::uint64_t binAt = 20 + std::uint64_t(jsonLength);
    if (binAt < length) {
        if (binAt + 8 > length || binAt % 4 != 0) {
            *problem = Text::tr("the GLB's binary chunk is truncated");
            return false;
        }
        const std::uint32_t binLength = u32(p + binAt), binType = u32(p + binAt + 4);
        if (binType == 0x004E4942 && binAt + 8 + binLength > length) {
            *problem =
                Text::tr("the file is truncated: its binary chunk needs %1 bytes, %2 are there")
                    .arg(binLength)
                    .arg(length - binAt - 8);
            return false;
        }
    }
    *json = QByteArray::fromRawData(p + 20, qsizetype(jsonLength));
    return true;
}

/// File access for tinygltf: only files under the glTF's own folder (tinygltf also looks in the
/// working directory, which has nothing to do with the file), and nothing at all when external
/// files are off. Remembers the first file that was missing, for the error message.
struct FileAccess
{
    QString base;
    bool allowed = true;
    QString missing;
};

bool fileExists(const std::string &path, void *user)
{
    auto *access = static_cast<FileAccess *>(user);
    const QFileInfo info(QString::fromStdString(path));
    const bool inside = !access->base.isEmpty() &&
                        QDir::cleanPath(info.absoluteFilePath())
                            .startsWith(QDir::cleanPath(access->base) + QLatin1Char('/'));
    if (access->allowed && inside && info.isFile())
        return true;
    if (access->missing.isEmpty() && inside)
        access->missing = info.fileName();
    return false;
}

std::string expandFilePath(const std::string &path, void *)
{
    return path;
}

bool readWholeFile(std::vector<unsigned char> *out, std::string *err, const std::string &path,
                   void *user)
{
    auto *access = static_cast<FileAccess *>(user);
    QFile file(QString::fromStdString(path));
    if (!access->allowed || file.size() > kMaxBytes || !file.open(QIODevice::ReadOnly)) {
        *err = "cannot read";
        return false;
    }
    const QByteArray bytes = file.readAll();
    out->assign(bytes.constData(), bytes.constData() + bytes.size());
    return true;
}

bool writeWholeFile(std::string *, const std::string &, const std::vector<unsigned char> &, void *)
{
    return false;
}

// Images are neither decoded nor kept (a texture is referred to by its file name).
bool skipImage(tinygltf::Image *, const int, std::string *, std::string *, int, int,
               const unsigned char *, int, void *)
{
    return true;
}

QString firstLine(const std::string &text)
{
    QString s = QString::fromStdString(text).trimmed();
    const qsizetype newline = s.indexOf(QLatin1Char('\n'));
    return newline < 0 ? s : s.left(newline);
}

bool parse(const QByteArray &bytes, const QString &path, const GltfReadOptions &options,
           tinygltf::Model *model, QString *problem)
{
    if (bytes.size() > kMaxBytes) {
        *problem = Text::tr("the file is larger than 2 GB");
        return false;
    }
    const bool binary = bytes.startsWith("glTF");
    QByteArray json = bytes;
    if (binary && !glbJson(bytes, &json, problem))
        return false;
    if (json.trimmed().isEmpty()) {
        *problem = Text::tr("the file is empty");
        return false;
    }
    if (jsonDepth(json.constData(), std::size_t(json.size()), kMaxJsonDepth) < 0) {
        *problem = Text::tr("its JSON is nested more than %1 levels deep").arg(kMaxJsonDepth);
        return false;
    }
    FileAccess access;
    access.base = QFileInfo(path).absolutePath();
    access.allowed = options.externalFiles;
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks({&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &access});
    loader.SetImageLoader(&skipImage, nullptr);
    std::string err, warn;
    const std::string base = access.base.toStdString();
    const bool ok =
        binary ? loader.LoadBinaryFromMemory(
                     model, &err, &warn, reinterpret_cast<const unsigned char *>(bytes.constData()),
                     unsigned(bytes.size()), base)
               : loader.LoadASCIIFromString(model, &err, &warn, json.constData(),
                                            unsigned(json.size()), base);
    if (ok)
        return true;
    if (!access.missing.isEmpty())
        *problem = Text::tr("the buffer file '%1' it refers to is missing or cannot be read")
                       .arg(access.missing);
    else
        *problem = Text::tr("not a valid glTF 2.0 file: %1")
                       .arg(err.empty() ? Text::tr("unknown error") : firstLine(err));
    return false;
}

} // namespace

QStringList ms3dLimitWarnings(const DocumentContent &content)
{
    QStringList out;
    auto over = [&out](qint64 count, int limit, const char *what) {
        if (count > limit)
            out << QCoreApplication::translate("GltfFormat", what).arg(count).arg(limit);
    };
    const int vertices = meshprops::sourceVertexCount(content.mesh);
    over(vertices, Ms3dLimits::MaxVertices,
         QT_TRANSLATE_NOOP("GltfFormat", "%1 vertices: an MS3D file holds at most %2; save the "
                                         "project as glTF"));
    over(qint64(content.mesh.n_faces()), Ms3dLimits::MaxTriangles,
         QT_TRANSLATE_NOOP("GltfFormat", "%1 triangles: an MS3D file holds at most %2; save the "
                                         "project as glTF"));
    over(content.rig.jointCount(), Ms3dLimits::MaxJoints,
         QT_TRANSLATE_NOOP("GltfFormat", "%1 joints: an MS3D file holds at most %2"));
    over(qint64(content.groups.size()), Ms3dLimits::MaxGroups,
         QT_TRANSLATE_NOOP("GltfFormat", "%1 groups: an MS3D file holds at most %2"));
    over(qint64(content.materials.size()), Ms3dLimits::MaxMaterials,
         QT_TRANSLATE_NOOP("GltfFormat", "%1 materials: an MS3D file holds at most %2"));
    auto fits = [](const QString &name) {
        if (name.size() > Ms3dLimits::MaxNameLength)
            return false;
        return std::all_of(name.begin(), name.end(),
                           [](QChar c) { return c.unicode() > 0 && c.unicode() <= 0xff; });
    };
    QStringList names;
    for (const RigJoint &j : content.rig.joints())
        if (!fits(j.name))
            names << j.name;
    for (const MeshGroup &g : content.groups)
        if (!fits(g.name))
            names << g.name;
    for (const Material &m : content.materials)
        if (!fits(m.name))
            names << m.name;
    if (!names.isEmpty())
        out << QCoreApplication::translate(
                   "GltfFormat",
                   "%n name(s) longer than 31 characters or not Latin-1, which MS3D cannot hold "
                   "(first: '%1')",
                   nullptr, int(names.size()))
                   .arg(names.first());
    return out;
}

bool readGltf(const QByteArray &bytes, const QString &path, const GltfReadOptions &options,
              DocumentContent *out, IoError *error, QStringList *warnings)
{
    auto fail = [&](const QString &reason) {
        if (error)
            *error = {path, {}, -1, reason};
        return false;
    };
    tinygltf::Model model;
    QString problem;
    if (!parse(bytes, path, options, &model, &problem))
        return fail(problem);
    GltfNodeGraph graph;
    if (!graph.build(model, &problem))
        return fail(problem);

    // Read into a content of its own: a refusal below leaves `out` as it was.
    DocumentContent read;
    QStringList found;
    bool done = false;
    const QJsonObject extras = fromGltfValue(model.asset.extras).toObject();
    if (!options.ignoreProjectData && extras.contains(QStringLiteral("marionette"))) {
        GltfProjectData data;
        if (decodeGltfProjectData(extras.value(QStringLiteral("marionette")).toObject(), &data,
                                  &problem, &found) &&
            importGltfProject(model, data, &read, &problem, &found)) {
            done = true;
        } else {
            found << Text::tr(
                         "the Marionette project data in the file was not used (%1); it was read "
                         "as a plain glTF")
                         .arg(problem);
        }
    }
    if (!done && !importGltfScene(model, graph, &read, &problem, &found))
        return fail(problem);
    // Every skin needs its joints' inverse bind matrices in 32-bit floats: a joint placed beyond
    // that range (offsets adding up past 3.4e38) could be neither drawn nor saved (found by
    // fuzz_gltfreader).
    const std::vector<Eigen::Matrix4d> rest = read.rig.restWorldMatrices();
    for (size_t i = 0; i < rest.size(); ++i) {
        const Eigen::Matrix4d inverse = rest[i].inverse();
        for (int k = 0; k < 16; ++k) {
            if (!std::isfinite(float(rest[i].data()[k])) ||
                !std::isfinite(float(inverse.data()[k])))
                return fail(Text::tr("joint '%1' lies beyond the range of 32-bit floats")
                                .arg(read.rig.joints()[i].name));
        }
    }
    *out = std::move(read);
    if (warnings) {
        *warnings << found;
        *warnings << ms3dLimitWarnings(*out);
    }
    return true;
}

} // namespace marionette
