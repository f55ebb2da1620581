// One frame of posing (issue 8 §9): BM_PoseFrame/65534 is what a rotate-gizmo drag costs per
// mouse move on a 65,534-vertex rigged body (LOA-1-sized rig) before the GPU: the pose previewed
// into the Document (DocumentPreview::setJoints, one ChangeEvent::Pose), FK and linear blend
// skinning of positions and normals (DeformedMesh::update, the cheap re-skin path), and the
// copy of both arrays into the byte buffers the viewport hands Qt 3D (MeshEntity's upload).
// The issue asks for ≤ 4 ms.

#include "../model/generatedmeshes.h"

#include "model/deformedmesh.h"
#include "model/document.h"
#include "model/documentpreview.h"

#include <benchmark/benchmark.h>

#include <QByteArray>

#include <cmath>

using namespace marionette;

namespace {

void BM_PoseFrame(benchmark::State &state)
{
    // 65,534 = 217 × 302: a closed tube of 217 vertices around and 302 along.
    const int around = 217;
    const int along = int(state.range(0)) / around;
    Document document;
    document.resetContent(testmeshes::riggedBody(around, along, false));
    DeformedMesh deformed;
    if (!deformed.rebuild(document.content()) || deformed.vertexCount() != state.range(0)) {
        state.SkipWithError("the rigged body did not build with the expected size");
        return;
    }
    // The drag turns the left shoulder (or the first joint with a parent) about its z axis.
    const Rig &rig = document.rig();
    JointId dragged = rig.findByHanimName(QStringLiteral("l_shoulder"));
    if (!dragged.isValid())
        dragged = rig.joints().back().id;
    DocumentPreview preview(&document);
    QByteArray positions, normals;
    int step = 0;
    for (auto _ : state) {
        RigJoint joint = *document.rig().joint(dragged);
        joint.pose = Eigen::Vector3d(0.0, 0.0, 0.8 * std::sin(0.05 * ++step));
        preview.setJoints({&joint, 1}, ChangeEvent::Pose);
        deformed.update(document.rig());
        const std::span<const float> p = deformed.vertexPositions();
        const std::span<const float> n = deformed.vertexNormals();
        positions = QByteArray(reinterpret_cast<const char *>(p.data()),
                               qsizetype(p.size() * sizeof(float)));
        normals = QByteArray(reinterpret_cast<const char *>(n.data()),
                             qsizetype(n.size() * sizeof(float)));
        benchmark::DoNotOptimize(positions.constData());
        benchmark::DoNotOptimize(normals.constData());
        benchmark::ClobberMemory();
    }
    preview.revert();
    state.counters["vertices"] = deformed.vertexCount();
    state.counters["joints"] = rig.jointCount();
}
BENCHMARK(BM_PoseFrame)->Arg(65534)->Unit(benchmark::kMillisecond);

} // namespace
