// glTF beside MS3D (bench_ms3dread.cpp, bench_ms3dcodec.cpp): a rigged tube of 65,534 vertices
// (MS3D's limit; ~130k triangles, 32 joints, 4 smooth influences per vertex, per-corner normals
// and UVs, keys on every other joint).
// * BM_GltfWrite/65534: document content → .glb bytes (split per corner, skin, animation, the
//   project data; serialised by tinygltf). The target is under 50 ms.
// * BM_GltfRead/65534: .glb bytes → document content (tinygltf parse, checked accessors, the
//   exact project import through MeshBuilder).

#include "model/documentcontent.h"
#include "model/io/gltfreader.h"
#include "model/io/gltfwriter.h"
#include "model/meshbuilder.h"
#include "model/meshproperties.h"

#include "benchutil.h"

#include <cmath>
#include <numbers>

namespace {

using namespace marionette;

/// A tube of `vertices` vertices (columns × rows grid) skinned along its length.
DocumentContent makeRig(int vertices)
{
    const int columns = 126; // 127 vertices around
    const int rows = vertices / (columns + 1) - 1;
    DocumentContent c;
    MeshBuilder builder((columns + 1) * (rows + 1), 2 * columns * rows);
    for (int r = 0; r <= rows; ++r)
        for (int col = 0; col <= columns; ++col) {
            const double a = 2 * std::numbers::pi * col / columns;
            builder.addVertex(
                {float(0.2 * std::cos(a)), float(1.8 * r / rows), float(0.2 * std::sin(a))});
        }
    for (int i = (columns + 1) * (rows + 1); i < vertices; ++i)
        builder.addVertex({0, 0, 0}); // up to the exact count (unused vertices)
    for (int r = 0; r < rows; ++r)
        for (int col = 0; col < columns; ++col) {
            const int a = r * (columns + 1) + col, b = a + 1, d = a + columns + 1, e = d + 1;
            const double angle = 2 * std::numbers::pi * (col + 0.5) / columns;
            std::array<OpenMesh::Vec3f, 3> n;
            n.fill(OpenMesh::Vec3f(float(std::cos(angle)), 0, float(std::sin(angle))));
            // Each corner gets its own vertex's UV (a cylindrical unwrap), as a textured rig has;
            // the flat normals per column make two glTF vertices of most file vertices.
            auto uvOf = [&](int row, int column) {
                return OpenMesh::Vec2f(float(column) / columns, float(row) / rows);
            };
            const std::array<OpenMesh::Vec2f, 3> first{uvOf(r, col), uvOf(r + 1, col),
                                                       uvOf(r, col + 1)};
            const std::array<OpenMesh::Vec2f, 3> second{uvOf(r, col + 1), uvOf(r + 1, col),
                                                        uvOf(r + 1, col + 1)};
            builder.addTriangle(a, d, b, &n, &first);
            builder.addTriangle(b, d, e, &n, &second);
        }
    builder.finish(&c.mesh);
    const int joints = 32;
    std::vector<RigJoint> rig;
    for (int j = 0; j < joints; ++j) {
        RigJoint joint;
        joint.id = JointId{std::uint32_t(j + 1)};
        joint.parent = JointId{std::uint32_t(j)};
        joint.name = "joint_" + QString::number(j);
        joint.offset = {0, j == 0 ? 0.0 : 1.8 / joints, 0};
        rig.push_back(joint);
    }
    c.rig.setJoints(rig);
    auto weights = meshprops::weights(c.mesh);
    for (size_t v = 0; v < c.mesh.n_vertices(); ++v) {
        const double y = c.mesh.point(Mesh::VertexHandle(int(v)))[1] / 1.8 * (joints - 1);
        std::vector<std::pair<JointId, float>> pairs;
        for (int j = 0; j < joints; ++j)
            if (std::abs(y - j) < 2.0)
                pairs.emplace_back(JointId{std::uint32_t(j + 1)}, float(2.0 - std::abs(y - j)));
        weights[v] = SkinInfluences::fromPairs(pairs).quantisedToPercent();
    }
    for (int j = 0; j < joints; j += 2) {
        JointKeys keys;
        for (int k = 0; k < 30; ++k)
            keys.rotation.push_back({float(k + 1) / 24.0f, {0.01f * k, 0.0f, 0.02f * k}});
        c.animation.keys.insert(JointId{std::uint32_t(j + 1)}, keys);
    }
    return c;
}

const DocumentContent &rig(int vertices)
{
    static DocumentContent cached;
    static int cachedFor = -1;
    if (cachedFor != vertices) {
        cached = makeRig(vertices);
        cachedFor = vertices;
    }
    return cached;
}

void BM_GltfWrite(benchmark::State &state)
{
    const DocumentContent &c = rig(int(state.range(0)));
    std::int64_t bytes = 0;
    for (auto _ : state) {
        GltfOutput out;
        QString problem;
        if (!writeGltf(c, {}, &out, &problem, nullptr)) {
            state.SkipWithError(problem.toStdString().c_str());
            break;
        }
        bytes = out.main.size();
    }
    state.SetBytesProcessed(state.iterations() * bytes);
    benchsupport::setTimePerItem(state, "per_vertex", double(state.range(0)));
    state.counters["triangles"] = double(c.mesh.n_faces());
    state.counters["mb"] = double(bytes) / (1024.0 * 1024.0);
}
BENCHMARK(BM_GltfWrite)->Arg(65534)->Unit(benchmark::kMillisecond);

void BM_GltfRead(benchmark::State &state)
{
    const DocumentContent &c = rig(int(state.range(0)));
    GltfOutput out;
    QString problem;
    if (!writeGltf(c, {}, &out, &problem, nullptr)) {
        state.SkipWithError(problem.toStdString().c_str());
        return;
    }
    for (auto _ : state) {
        DocumentContent content;
        IoError error;
        if (!readGltf(out.main, QStringLiteral("bench.glb"), {}, &content, &error, nullptr)) {
            state.SkipWithError(error.message().toStdString().c_str());
            break;
        }
        if (content.mesh.n_faces() != c.mesh.n_faces()) {
            state.SkipWithError("the read gave another mesh");
            break;
        }
    }
    state.SetBytesProcessed(state.iterations() * out.main.size());
    benchsupport::setTimePerItem(state, "per_vertex", double(state.range(0)));
}
BENCHMARK(BM_GltfRead)->Arg(65534)->Unit(benchmark::kMillisecond);

} // namespace
