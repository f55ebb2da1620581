// libFuzzer target for one mesh reader (FUZZ_EXTENSION: obj, off, ply, stl, om), through the
// whole import path a user's file takes (FormatRegistry::readFile: the checks, Marionette's own
// parsers or OpenMesh's readers, triangulation, the OpenMesh mesh, groups and materials). Every
// input is either refused with an error naming the file, leaving the content untouched, or read
// into a consistent document that can be saved as MS3D unless it holds more than the format's
// counts (issue 10 §1 and §2). Any violation aborts, which libFuzzer reports.
//
// Build: tests/fuzz/clang/CMakeLists.txt. Run: tools/dev.sh fuzz [SECONDS].

#include "fuzzutil.h"

#include "model/documentcontent.h"
#include "model/io/formatregistry.h"
#include "model/io/ms3dconversion.h"
#include "model/io/ms3dfit.h"
#include "model/io/ms3dnames.h"
#include "model/meshproperties.h"

#include <cstdint>

#ifndef FUZZ_EXTENSION
#error "FUZZ_EXTENSION must name the format (obj, off, ply, stl, om)"
#endif

using namespace marionette;

namespace {

const char *const kTarget = "fuzz_" FUZZ_EXTENSION;

void checkConsistent(const DocumentContent &c)
{
    const Mesh &mesh = c.mesh;
    if (mesh.n_faces() == 0)
        fuzzutil::die(kTarget, "read a mesh without faces");
    const int vertices = int(mesh.n_vertices());
    const int sources = meshprops::sourceVertexCount(mesh);
    const auto source = meshprops::sourceVertex(mesh);
    if (sources <= 0 || sources > vertices || int(source.size()) != vertices)
        fuzzutil::die(kTarget, "inconsistent source vertices");
    for (int v = 0; v < vertices; ++v) {
        if (source[v] < 0 || source[v] >= sources || (v < sources && source[v] != v))
            fuzzutil::die(kTarget, "bad source vertex", QString::number(v));
        const OpenMesh::Vec3f p = mesh.point(OpenMesh::VertexHandle(v));
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
            fuzzutil::die(kTarget, "a vertex is not finite");
    }
    const auto groups = meshprops::faceGroup(mesh);
    std::vector<int> perGroup(c.groups.size(), 0);
    for (int g : groups) {
        if (g < 0 || size_t(g) >= c.groups.size())
            fuzzutil::die(kTarget, "a face is in no group");
        ++perGroup[size_t(g)];
    }
    for (size_t g = 0; g < c.groups.size(); ++g) {
        const MeshGroup &group = c.groups[g];
        if (group.materialIndex < -1 || group.materialIndex >= int(c.materials.size()))
            fuzzutil::die(kTarget, "a group's material does not exist");
        if (int(group.triangleOrder.size()) != perGroup[g])
            fuzzutil::die(kTarget, "a group's triangle list does not match its faces");
        for (int t : group.triangleOrder) {
            if (t < 0 || t >= int(mesh.n_faces()) || groups[size_t(t)] != int(g))
                fuzzutil::die(kTarget, "a group lists a face of another group");
        }
    }
    for (auto face : mesh.faces()) {
        int corners = 0;
        for (auto heh : mesh.fh_range(face)) {
            ++corners;
            const OpenMesh::Vec3f n = mesh.normal(heh);
            const OpenMesh::Vec2f uv = mesh.texcoord2D(heh);
            if (!std::isfinite(n[0]) || !std::isfinite(n[1]) || !std::isfinite(n[2]) ||
                !std::isfinite(uv[0]) || !std::isfinite(uv[1]))
                fuzzutil::die(kTarget, "a corner normal or UV is not finite");
        }
        if (corners != 3)
            fuzzutil::die(kTarget, "a face is not a triangle");
    }
    // Issue 10 §2: whatever was imported can be saved as MS3D, unless it is too big for it.
    for (const Ms3dFitProblem &p : ms3dFitProblems(c)) {
        using Kind = Ms3dFitProblem::Kind;
        if (p.kind == Kind::GroupName || p.kind == Kind::MaterialName ||
            p.kind == Kind::JointName || p.kind == Kind::Weights)
            fuzzutil::die(kTarget, "imported content MS3D cannot hold:", p.description);
    }
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    fuzzutil::ensureApplication();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QString path = fuzzutil::inputFile(FUZZ_EXTENSION, data, size);
    DocumentContent content;
    content.groups.push_back({QStringLiteral("sentinel"), 0, -1, {}, {}});
    IoError error;
    QStringList warnings, notes;
    ReadOptions options;
    options.notes = &notes;
    if (!FormatRegistry::readFile(path, &content, &error, &warnings, options)) {
        if (error.file != path || error.reason.isEmpty())
            fuzzutil::die(kTarget, "incomplete error:", error.message());
        if (content.groups.size() != 1 || content.groups[0].name != QLatin1String("sentinel") ||
            content.mesh.n_vertices() != 0)
            fuzzutil::die(kTarget, "a failed read changed its output");
        return 0;
    }
    checkConsistent(content);
    return 0;
}
