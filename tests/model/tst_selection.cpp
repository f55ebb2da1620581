// Vertex and face selection: the MS3D selected flags through DocumentSelection (one transaction,
// no undo step, corner copies follow their file vertex, hidden elements stay unselected) and the
// selection queries (grow, shrink, linked, by joint, box and lasso with back faces ignored).

#include "commandtestsupport.h"

#include "generatedmeshes.h"

#include "model/commands/setweightscommand.h"
#include "model/io/ms3dformat.h"
#include "model/meshbuilder.h"
#include "model/meshproperties.h"
#include "model/modelling/groupoperations.h"
#include "model/selection/documentselection.h"
#include "model/selection/selectionqueries.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <Eigen/Geometry>

using namespace marionette;
using namespace marionette::testing;

namespace {

/// A flat columns × rows grid in the XY plane facing +Z, vertex (c, r) = r * columns + c.
Mesh flatGrid(int columns, int rows)
{
    return testmeshes::gridMesh(columns, rows, [columns, rows](double u, double v) {
        return Eigen::Vector3d(u * (columns - 1), v * (rows - 1), 0.0);
    });
}

/// Two separate triangles (two parts).
Mesh twoIslands()
{
    MeshBuilder builder;
    for (float x : {0.0f, 5.0f}) {
        builder.addVertex({x, 0, 0});
        builder.addVertex({x + 1, 0, 0});
        builder.addVertex({x, 1, 0});
    }
    builder.addTriangle(0, 1, 2);
    builder.addTriangle(3, 4, 5);
    return builder.finish();
}

std::unique_ptr<Document> documentWith(Mesh mesh)
{
    auto doc = std::make_unique<Document>();
    DocumentContent content;
    content.mesh = std::move(mesh);
    doc->resetContent(std::move(content));
    return doc;
}

std::vector<float> positionsOf(const Mesh &mesh)
{
    std::vector<float> out;
    for (const auto v : mesh.vertices()) {
        const auto p = mesh.point(v);
        out.insert(out.end(), {p[0], p[1], p[2]});
    }
    return out;
}

std::vector<std::uint32_t> trianglesOf(const Mesh &mesh)
{
    std::vector<std::uint32_t> out;
    for (const auto f : mesh.faces()) {
        for (const auto v : mesh.fv_range(f))
            out.push_back(std::uint32_t(v.idx()));
    }
    return out;
}

/// An orthographic camera looking down -Z (from +Z) at the XY plane, `size` pixels square,
/// showing x, y in [-1, extent + 1].
SelectionView frontView(double extent, double size, bool ignoreBackFaces = true)
{
    const double lo = -1.0;
    const double hi = extent + 1.0;
    Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
    ortho(0, 0) = 2.0 / (hi - lo);
    ortho(0, 3) = -(hi + lo) / (hi - lo);
    ortho(1, 1) = 2.0 / (hi - lo);
    ortho(1, 3) = -(hi + lo) / (hi - lo);
    ortho(2, 2) = -0.1; // depth: z towards the camera is nearer
    SelectionView view;
    view.viewProjection = ortho;
    view.size = {size, size};
    view.ignoreBackFaces = ignoreBackFaces;
    return view;
}

QPolygonF pixelRect(double x0, double y0, double x1, double y1)
{
    return QPolygonF(QRectF(QPointF(x0, y0), QPointF(x1, y1)));
}

} // namespace

class TestSelection : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void selectOpsAndNotifications();
    void selectionIsNotAnUndoStepNorAModification();
    void cornerCopiesFollowTheirVertex();
    void hiddenElementsStayUnselected();
    void hiddenGroupsStayUnselected();
    void selectionSurvivesMs3dRoundTrip();
    void growShrinkLinked();
    void facesGrowShrinkAndConversions();
    void verticesByJoint();
    void boxAndLassoInScreenSpace();
    void backFacesAreIgnored();
    void nearestVertexToAClick();
};

void TestSelection::selectOpsAndNotifications()
{
    auto doc = documentWith(flatGrid(4, 4));
    QSignalSpy spy(doc.get(), &Document::changed);
    QVERIFY(
        DocumentSelection::selectVertices(*doc, std::vector<int>{1, 2, 3}, SelectionOp::Replace));
    QCOMPARE(spy.count(), 1);
    QCOMPARE(int(spy.last().at(0).value<ChangeEvent>().parts), int(ChangeEvent::Selection));
    QCOMPARE(DocumentSelection::selectedVertices(doc->mesh()), (std::vector<int>{1, 2, 3}));
    QVERIFY(DocumentSelection::selectVertices(*doc, std::vector<int>{5}, SelectionOp::Add));
    QCOMPARE(DocumentSelection::selectedVertices(doc->mesh()), (std::vector<int>{1, 2, 3, 5}));
    QVERIFY(DocumentSelection::selectVertices(*doc, std::vector<int>{2, 7}, SelectionOp::Remove));
    QCOMPARE(DocumentSelection::selectedVertices(doc->mesh()), (std::vector<int>{1, 3, 5}));
    QVERIFY(DocumentSelection::selectVertices(*doc, std::vector<int>{1, 2}, SelectionOp::Toggle));
    QCOMPARE(DocumentSelection::selectedVertices(doc->mesh()), (std::vector<int>{2, 3, 5}));
    // Nothing changes: nothing is announced.
    spy.clear();
    QVERIFY(!DocumentSelection::selectVertices(*doc, std::vector<int>{3}, SelectionOp::Add));
    QCOMPARE(spy.count(), 0);
    QVERIFY(DocumentSelection::invertVertices(*doc));
    QCOMPARE(DocumentSelection::selectedVertexCount(doc->mesh()), 16 - 3);
    QVERIFY(DocumentSelection::clearVertices(*doc));
    QCOMPARE(DocumentSelection::selectedVertexCount(doc->mesh()), 0);
    QVERIFY(DocumentSelection::selectAllFaces(*doc));
    QCOMPARE(DocumentSelection::selectedFaceCount(doc->mesh()), 18);
    QVERIFY(DocumentSelection::selectFaces(*doc, std::vector<int>{0, 17}, SelectionOp::Remove));
    QCOMPARE(DocumentSelection::selectedFaceCount(doc->mesh()), 16);
    QVERIFY(!DocumentSelection::isFaceSelected(doc->mesh(), 0));
    QVERIFY(DocumentSelection::isFaceSelected(doc->mesh(), 1));
    // Out-of-range indices are ignored, never written.
    QVERIFY(!DocumentSelection::selectVertices(*doc, std::vector<int>{-1, 99}, SelectionOp::Add));
}

void TestSelection::selectionIsNotAnUndoStepNorAModification()
{
    auto doc = makeDocument();
    QVERIFY(DocumentSelection::selectVertices(*doc, std::vector<int>{0, 1}, SelectionOp::Replace));
    QCOMPARE(doc->undoStack()->count(), 0);
    QVERIFY(!doc->isModified());
}

void TestSelection::cornerCopiesFollowTheirVertex()
{
    // makeMesh() repeats triangle (0, 1, 3): vertices 16..18 are corner copies of 0, 1, 3.
    auto doc = makeDocument();
    const Mesh &mesh = doc->mesh();
    const int sources = meshprops::sourceVertexCount(mesh);
    QVERIFY(static_cast<int>(mesh.n_vertices()) > sources);
    const int copy = sources; // the first copy
    const int source = meshprops::sourceVertex(mesh)[copy];
    QVERIFY(DocumentSelection::selectVertices(*doc, std::vector<int>{copy}, SelectionOp::Replace));
    // Selecting a copy selects the file vertex; the list holds file vertices only.
    QCOMPARE(DocumentSelection::selectedVertices(doc->mesh()), std::vector<int>{source});
    QVERIFY(DocumentSelection::isVertexSelected(doc->mesh(), copy));
    QVERIFY(DocumentSelection::selectVertices(*doc, std::vector<int>{source}, SelectionOp::Remove));
    QVERIFY(!DocumentSelection::isVertexSelected(doc->mesh(), copy));
}

void TestSelection::hiddenElementsStayUnselected()
{
    Mesh mesh = flatGrid(3, 3);
    meshprops::vertexFlags(mesh)[4] = DocumentSelection::kHiddenFlag;
    meshprops::faceFlags(mesh)[2] = DocumentSelection::kHiddenFlag;
    auto doc = documentWith(std::move(mesh));
    QVERIFY(DocumentSelection::selectAllVertices(*doc));
    QCOMPARE(DocumentSelection::selectedVertexCount(doc->mesh()), 8);
    QVERIFY(!DocumentSelection::isVertexSelected(doc->mesh(), 4));
    QCOMPARE(int(meshprops::vertexFlags(doc->mesh())[4]), int(DocumentSelection::kHiddenFlag));
    QVERIFY(DocumentSelection::selectAllFaces(*doc));
    QCOMPARE(DocumentSelection::selectedFaceCount(doc->mesh()), 7);
}

void TestSelection::hiddenGroupsStayUnselected()
{
    // Issue 9 §3: a group hidden in the Groups panel is not drawn, so no click, box or Select
    // All may take its faces, nor the vertices only those faces use.
    auto doc = std::make_unique<Document>();
    DocumentContent content;
    content.mesh = twoIslands();
    content.groups = {MeshGroup{}, MeshGroup{}};
    content.groups[0].name = QStringLiteral("shown");
    content.groups[1].name = QStringLiteral("hidden");
    content.groups[1].flags = kGroupHidden;
    meshprops::faceGroup(content.mesh)[1] = 1;
    doc->resetContent(std::move(content));
    QVERIFY(DocumentSelection::selectAllFaces(*doc));
    QCOMPARE(DocumentSelection::selectedFaces(doc->mesh()), std::vector<int>{0});
    QVERIFY(DocumentSelection::selectAllVertices(*doc));
    QCOMPARE(DocumentSelection::selectedVertices(doc->mesh()), (std::vector<int>{0, 1, 2}));
    const std::vector<int> hiddenFace{1};
    QVERIFY(!DocumentSelection::selectFaces(*doc, hiddenFace, SelectionOp::Add));
    // Shown again, it can be selected.
    DocumentContent shown = doc->content();
    shown.groups[1].flags = 0;
    doc->resetContent(std::move(shown));
    QVERIFY(DocumentSelection::selectFaces(*doc, hiddenFace, SelectionOp::Add));
    QVERIFY(DocumentSelection::isFaceSelected(doc->mesh(), 1));
}

void TestSelection::selectionSurvivesMs3dRoundTrip()
{
    auto doc = makeDocument();
    QVERIFY(
        DocumentSelection::selectVertices(*doc, std::vector<int>{2, 4, 6}, SelectionOp::Replace));
    QVERIFY(DocumentSelection::selectFaces(*doc, std::vector<int>{1, 3}, SelectionOp::Replace));
    QTemporaryDir dir;
    const QString path = dir.filePath("selected.ms3d");
    Ms3dFormat format;
    IoError error;
    QStringList warnings;
    QVERIFY2(format.write(path, doc->content(), WriteOptions{}, &error, &warnings),
             qPrintable(error.message()));
    DocumentContent back;
    QVERIFY2(format.read(path, &back, &error, &warnings), qPrintable(error.message()));
    QCOMPARE(DocumentSelection::selectedVertices(back.mesh), (std::vector<int>{2, 4, 6}));
    QCOMPARE(DocumentSelection::selectedFaces(back.mesh), (std::vector<int>{1, 3}));
}

void TestSelection::growShrinkLinked()
{
    // 5 x 5 grid: the centre vertex 12; its grown ring is the 3 x 3 block plus the two diagonal
    // corners the triangulation connects it to.
    const Mesh mesh = flatGrid(5, 5);
    const std::vector<int> centre{12};
    const std::vector<int> grown = grownVertices(mesh, centre);
    // Edge neighbours of (2,2) with diagonals (c,r)-(c+1,r+1): 7, 11, 13, 17, 6, 18.
    QCOMPARE(grown, (std::vector<int>{6, 7, 11, 12, 13, 17, 18}));
    QCOMPARE(shrunkVertices(mesh, grown), centre);
    QVERIFY(shrunkVertices(mesh, centre).empty());
    const Mesh islands = twoIslands();
    QCOMPARE(linkedVertices(islands, std::vector<int>{4}), (std::vector<int>{3, 4, 5}));
    QCOMPARE(linkedVertices(islands, std::vector<int>{0, 5}), (std::vector<int>{0, 1, 2, 3, 4, 5}));
    QVERIFY(linkedVertices(islands, {}).empty());
}

void TestSelection::facesGrowShrinkAndConversions()
{
    // 8 x 8 vertices: 7 x 7 cells, two triangles each; cell (3, 3) in the middle holds faces
    // 48 and 49, far from the border.
    const Mesh mesh = flatGrid(8, 8);
    const std::vector<int> grown = grownFaces(mesh, std::vector<int>{48});
    QVERIFY(grown.size() > 1);
    QVERIFY(std::find(grown.begin(), grown.end(), 48) != grown.end());
    QCOMPARE(shrunkFaces(mesh, grown), std::vector<int>{48});
    // At the border of the mesh nothing outside holds a face back.
    QCOMPARE(shrunkFaces(mesh, std::vector<int>{0}), std::vector<int>{});
    QCOMPARE(verticesOfFaces(mesh, std::vector<int>{0}).size(), size_t(3));
    // The corners of faces cover at least those faces again.
    const std::vector<int> corners = verticesOfFaces(mesh, std::vector<int>{0, 1});
    const std::vector<int> back = facesOfVertices(mesh, corners);
    QCOMPARE(back, (std::vector<int>{0, 1}));
    QCOMPARE(linkedFaces(twoIslands(), std::vector<int>{1}), std::vector<int>{1});
}

void TestSelection::verticesByJoint()
{
    auto doc = makeDocument();
    const JointId knee = idOf(*doc, "l_knee");
    const JointId hip = idOf(*doc, "l_hip");
    SkinInfluences half;
    half.joints = {knee, hip, {}, {}};
    half.weights = {0.5f, 0.5f, 0.0f, 0.0f};
    PUSH(std::make_unique<SetWeightsCommand>(
        doc.get(), std::vector<int>{0, 1, 2},
        std::vector<SkinInfluences>{SkinInfluences::single(knee), half,
                                    SkinInfluences::single(hip)}));
    const std::vector<int> strong = verticesInfluencedBy(doc->mesh(), knee, 0.6f);
    QVERIFY(std::find(strong.begin(), strong.end(), 0) != strong.end());
    QVERIFY(std::find(strong.begin(), strong.end(), 1) == strong.end());
    const std::vector<int> any = verticesInfluencedBy(doc->mesh(), knee, 0.0f);
    QVERIFY(std::find(any.begin(), any.end(), 1) != any.end());
    QVERIFY(std::find(any.begin(), any.end(), 2) == any.end());
}

void TestSelection::boxAndLassoInScreenSpace()
{
    const Mesh mesh = flatGrid(5, 5); // x, y in 0..4
    const std::vector<float> positions = positionsOf(mesh);
    const std::vector<std::uint32_t> triangles = trianglesOf(mesh);
    // 600 px show -1..5, so one model unit is 100 px and x = 0 is at pixel 100; y is flipped.
    const SelectionView view = frontView(4.0, 600.0);
    // A box around x in [0.5, 2.5], y in [0.5, 2.5] (pixels y: 600 - 100 * (y + 1)).
    const QPolygonF box = pixelRect(150, 600 - 350, 350, 600 - 150);
    QCOMPARE(verticesInRegion(mesh, positions, triangles, view, box),
             (std::vector<int>{6, 7, 11, 12}));
    // A lasso triangle around vertices (0,0), (1,0), (0,1) only.
    QPolygonF lasso;
    lasso << QPointF(80, 520) << QPointF(230, 520) << QPointF(80, 370);
    QCOMPARE(verticesInRegion(mesh, positions, triangles, view, lasso),
             (std::vector<int>{0, 1, 5}));
    // Faces: the two triangles of cell (0, 0) have their centres inside a box around it.
    const QPolygonF cell = pixelRect(100, 600 - 200, 200, 600 - 100);
    QCOMPARE(facesInRegion(positions, triangles, view, cell), (std::vector<int>{0, 1}));
}

void TestSelection::backFacesAreIgnored()
{
    // The grid faces +Z; seen from -Z (a mirrored view) every face is a back face.
    const Mesh mesh = flatGrid(3, 3);
    const std::vector<float> positions = positionsOf(mesh);
    const std::vector<std::uint32_t> triangles = trianglesOf(mesh);
    SelectionView front = frontView(2.0, 400.0);
    SelectionView back = front;
    // Looking from behind: x flips on screen, which turns every triangle's winding.
    back.viewProjection =
        Eigen::DiagonalMatrix<double, 4>(-1.0, 1.0, -1.0, 1.0) * front.viewProjection;
    const QPolygonF everything = pixelRect(0, 0, 400, 400);
    QCOMPARE(verticesInRegion(mesh, positions, triangles, front, everything).size(), size_t(9));
    QVERIFY(verticesInRegion(mesh, positions, triangles, back, everything).empty());
    QVERIFY(facesInRegion(positions, triangles, back, everything).empty());
    back.ignoreBackFaces = false;
    QCOMPARE(verticesInRegion(mesh, positions, triangles, back, everything).size(), size_t(9));
    QCOMPARE(facesInRegion(positions, triangles, back, everything).size(), size_t(8));
}

void TestSelection::nearestVertexToAClick()
{
    const Mesh mesh = flatGrid(5, 5);
    const std::vector<float> positions = positionsOf(mesh);
    const std::vector<std::uint32_t> triangles = trianglesOf(mesh);
    const SelectionView view = frontView(4.0, 600.0);
    // Vertex 12 = (2, 2) is at pixel (300, 300).
    QCOMPARE(vertexAtPixel(mesh, positions, triangles, view, {305, 296}, 10.0), 12);
    QCOMPARE(vertexAtPixel(mesh, positions, triangles, view, {350, 350}, 10.0), -1);
}

QTEST_GUILESS_MAIN(TestSelection)
#include "tst_selection.moc"
