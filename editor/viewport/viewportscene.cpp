#include "viewportscene.h"

#include "geometryentity.h"
#include "gridentity.h"
#include "meshentity.h"
#include "posegizmos.h"
#include "referenceplanes.h"
#include "selectionoverlay.h"
#include "skeletonentity.h"
#include "surfacedata.h"
#include "viewhud.h"
#include "viewportantialiasing.h"
#include "viewportinput.h"
#include "viewportmaterials.h"
#include "viewportwidget.h"
#include "viewportwindow.h"

#include "editor/tools/jointpicker.h"
#include "model/document.h"
#include "model/meshproperties.h"

#include <Qt3DCore/QEntity>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSettings>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QMatrix4x4>
#include <QTimer>
#include <QWidget>

#include <cmath>

namespace marionette {

namespace {

constexpr int kGapPx = 2;
const QColor kBorder(20, 21, 24);

QString viewTitle(ViewKind view)
{
    switch (view) {
    case ViewKind::Front:
        return QCoreApplication::translate("ViewportWidget", "Front");
    case ViewKind::Side:
        return QCoreApplication::translate("ViewportWidget", "Side (right)");
    case ViewKind::Top:
        return QCoreApplication::translate("ViewportWidget", "Top");
    case ViewKind::Perspective:
        break;
    }
    return QCoreApplication::translate("ViewportWidget", "Perspective");
}

QMatrix4x4 toQt(const Eigen::Matrix4d &m)
{
    QMatrix4x4 q;
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c)
            q(r, c) = float(m(r, c));
    }
    return q;
}

QVector3D toQt(const Eigen::Vector3d &v)
{
    return {float(v.x()), float(v.y()), float(v.z())};
}

constexpr std::array<ViewKind, kViewCount> kViews = {ViewKind::Front, ViewKind::Side, ViewKind::Top,
                                                     ViewKind::Perspective};

} // namespace

ViewportScene::ViewportScene(EditorState *state, ViewportWidget *widget)
    : m_state(state), m_cameras{ViewCamera(ViewKind::Front), ViewCamera(ViewKind::Side),
                                ViewCamera(ViewKind::Top), ViewCamera(ViewKind::Perspective)}
{
    m_window = new ViewportWindow(viewportSampleCount());
    m_container = QWidget::createWindowContainer(m_window, widget);
    m_container->setFocusPolicy(Qt::StrongFocus);
    m_container->setMinimumSize(64, 64);

    m_root = new Qt3DCore::QEntity;
    m_frameGraph = std::make_unique<QuadFrameGraph>(m_window, m_root, kBorder);
    m_window->setActiveFrameGraph(m_frameGraph->root());
    // Idle editor, idle CPU: Qt3D draws only when something changed.
    m_window->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::OnDemand);

    const QuadFrameGraph::SharedLayers &layers = m_frameGraph->layers();
    m_references = new ReferencePlanes({m_frameGraph->view(ViewKind::Front).reference,
                                        m_frameGraph->view(ViewKind::Side).reference,
                                        m_frameGraph->view(ViewKind::Top).reference},
                                       m_root);
    for (ViewKind view : kViews) {
        const int i = viewIndex(view);
        const QuadFrameGraph::View &nodes = m_frameGraph->view(view);
        m_backgrounds[i] = new GeometryEntity(Qt3DRender::QGeometryRenderer::Triangles, m_root);
        m_backgrounds[i]->addComponent(viewportmaterials::createFlat(
            viewportmaterials::FlatStyle::ClipSpace, Qt::white, m_backgrounds[i]));
        m_backgrounds[i]->addComponent(nodes.background);
        m_backgrounds[i]->setData(view == ViewKind::Perspective
                                      ? backgroundQuad(QColor(74, 80, 90), QColor(38, 40, 45))
                                      : backgroundQuad(QColor(60, 63, 69), QColor(45, 47, 52)));
        m_grids[i] = new GridEntity(view, m_root);
        m_grids[i]->addComponent(nodes.grid);
        m_huds[i] = new ViewHud(viewTitle(view), m_root);
        m_huds[i]->addComponent(nodes.hud);
        nodes.hudCamera->setPosition(QVector3D(0, 0, 0));
        nodes.hudCamera->setViewCenter(QVector3D(0, 0, -1));
        nodes.hudCamera->setUpVector(QVector3D(0, 1, 0));
    }
    m_mesh = new MeshEntity(layers.mesh, layers.wireframe, m_root);
    m_skeleton = new SkeletonEntity(layers.skeleton, m_root);
    m_selection = new SelectionOverlay(layers.wireframe, m_root);
    std::array<Qt3DRender::QLayer *, kViewCount> overlayLayers{};
    for (ViewKind view : kViews)
        overlayLayers[viewIndex(view)] = m_frameGraph->view(view).overlay;
    m_gizmos = new PoseGizmos(overlayLayers, layers.overlay, m_root);
    m_window->setRootEntity(m_root);

    m_navigationTimer = new QTimer(m_container);
    m_navigationTimer->setSingleShot(true);
    m_navigationTimer->setInterval(300);
    connect(m_navigationTimer, &QTimer::timeout, this, [this] {
        // Still dragging (frames slower than the interval): stay coarse.
        if (m_input && m_input->isNavigating())
            m_navigationTimer->start();
        else
            m_mesh->setNavigating(false);
    });

    m_input = std::make_unique<ViewportInput>(this, widget);
    m_window->setInputHandler(m_input.get());

    connect(state, &EditorState::documentChanged, this, &ViewportScene::setDocument);
    connect(state->posedMesh(), &PosedMesh::changed, this, &ViewportScene::meshChanged);
    connect(state, &EditorState::selectionModeChanged, this,
            &ViewportScene::updateSelectionOverlay);
    connect(state, &EditorState::toolOverlayChanged, this, &ViewportScene::updateToolOverlay);
    connect(state, &EditorState::weightDisplayChanged, this, [this] { updateWeightColors(); });
    connect(state, &EditorState::selectionChanged, this, [this] {
        // The heat map shows the current joint: only a change of that joint recolours.
        if (m_state->weightDisplay() == WeightDisplay::ActiveJoint &&
            m_state->currentJoint() != m_heatJoint)
            updateWeightColors();
    });
    connect(state, &EditorState::selectionChanged, this, &ViewportScene::updateSkeleton);
    connect(state, &EditorState::hoveredJointChanged, this, &ViewportScene::updateSkeleton);
    connect(state, &EditorState::shadingModeChanged, this, &ViewportScene::updateShading);
    connect(state, &EditorState::cursor3dChanged, this, [this] {
        for (ViewKind view : kViews)
            updateCursorMark(view);
    });
    const auto gizmos = [this] { updateGizmos(); };
    connect(state, &EditorState::selectionChanged, this, gizmos);
    connect(state, &EditorState::gizmosChanged, this, gizmos);
    connect(state, &EditorState::dhFramesChanged, this, gizmos);
    connect(state, &EditorState::reachCloudChanged, this, [this] {
        m_gizmos->updateReachCloud(*m_state);
        m_frameGraph->setOverlayEnabled(m_gizmos->hasContent());
    });
    m_window->resize(widget->size().isEmpty() ? QSize(800, 600) : widget->size());
    relayout();
    updateShading();
    ChangeEvent everything;
    everything.parts = ChangeEvent::Everything;
    meshChanged(everything);
    setDocument(state->document());
    // The mesh came before the document: the textured mode's parts need both.
    if (m_surfaceStale)
        updateShading();
}

ViewportScene::~ViewportScene()
{
    m_window->setInputHandler(nullptr);
}

void ViewportScene::setDocument(Document *document)
{
    disconnect(m_documentConnection);
    m_document = document;
    if (document) {
        m_documentConnection =
            connect(document, &Document::changed, this, &ViewportScene::documentChanged);
    }
    ChangeEvent everything;
    everything.parts = ChangeEvent::Everything;
    documentChanged(everything);
}

void ViewportScene::documentChanged(const ChangeEvent &event)
{
    const bool everything = event.isEverything();
    const bool structural = event.touchesAny(ChangeEvent::MeshTopology | ChangeEvent::MeshGeometry |
                                             ChangeEvent::Hierarchy);
    if (everything || structural)
        updateModelSize();
    if (everything || event.touchesAny(ChangeEvent::Hierarchy | ChangeEvent::RestTransforms |
                                       ChangeEvent::JointProperties | ChangeEvent::Pose))
        updateSkeleton();
    if (!everything && event.touches(ChangeEvent::Materials) &&
        !event.touches(ChangeEvent::MeshTopology))
        updateSurface();
    if (everything || event.touchesAny(ChangeEvent::kJointParts))
        updateGizmos();
    if (everything || event.touches(ChangeEvent::ReferenceImages))
        m_references->sync(m_document ? m_document->referenceImages()
                                      : std::vector<ReferenceImage>{});
    if (everything)
        frameBox(modelBounds(), std::nullopt);
    // What is under a still cursor may have moved (undo, a panel edit).
    if (m_input)
        m_input->refreshHover();
}

void ViewportScene::meshChanged(const ChangeEvent &event)
{
    // PosedMesh has already followed the document; only the buffers that changed are sent.
    const MeshArrays arrays = m_state->posedMesh()->arrays();
    if (event.isEverything() || event.touches(ChangeEvent::MeshTopology)) {
        m_mesh->setMesh(arrays);
        updateWeightColors();
        // A new document (or folder) finds its textures afresh.
        if (event.isEverything())
            m_textures.clear();
        updateSurface();
    } else {
        if (event.touches(ChangeEvent::MeshGeometry))
            m_mesh->updateGeometry(arrays);
        // A pose being dragged re-skins every frame: a big mesh shows its navigation proxy
        // meanwhile (the same vertex buffers, fewer triangles), full quality once it rests.
        if (event.touches(ChangeEvent::Pose) && m_document && m_document->isInteracting())
            noteNavigation();
        if (event.touches(ChangeEvent::Weights))
            updateWeightColors(event.vertices, event.vertices.empty());
    }
    if (event.isEverything() ||
        event.touchesAny(ChangeEvent::MeshTopology | ChangeEvent::MeshGeometry |
                         ChangeEvent::Selection))
        updateSelectionOverlay();
}

void ViewportScene::updateWeightColors(std::span<const int> vertices, bool all)
{
    const WeightDisplay display = m_state->weightDisplay();
    const Document *document = m_state->document();
    if (display == WeightDisplay::Off || !document || document->mesh().n_vertices() == 0) {
        m_heatJoint = {};
        m_mesh->setVertexColors({});
        return;
    }
    const WeightHeatMap::Mode mode = display == WeightDisplay::ActiveJoint
                                         ? WeightHeatMap::Mode::JointWeight
                                         : WeightHeatMap::Mode::InfluenceCount;
    const JointId joint = m_state->currentJoint();
    const Mesh &mesh = document->mesh();
    const bool same = m_heatMap.mode() == mode && m_heatMap.joint() == joint &&
                      m_heatMap.colors().size() == mesh.n_vertices();
    if (all || !same) {
        m_heatMap.rebuild(mesh, mode, joint);
    } else {
        // A brush dab: recolour only what it touched.
        const std::span<const SkinInfluences> weights = meshprops::weights(mesh);
        std::vector<SkinInfluences> changed;
        changed.reserve(vertices.size());
        for (int v : vertices)
            changed.push_back(static_cast<size_t>(v) < weights.size() ? weights[v]
                                                                      : SkinInfluences{});
        m_heatMap.update(vertices, changed);
    }
    m_heatJoint = joint;
    m_mesh->setVertexColors(m_heatMap.colors());
}

void ViewportScene::updateSelectionOverlay()
{
    // The state's document: PosedMesh announces a new document before this scene hears of it.
    m_selection->update(m_state->document(), *m_state->posedMesh(), m_state->selectionMode());
}

void ViewportScene::updateToolOverlay()
{
    const ToolOverlay &overlay = m_state->toolOverlay();
    for (ViewKind view : kViews)
        m_huds[viewIndex(view)]->setToolPath(view == overlay.view ? overlay.path : QPolygonF(),
                                             overlay.closed, overlay.color);
}

void ViewportScene::updateModelSize()
{
    const DocumentContent empty;
    const DocumentContent &content = m_document ? m_document->content() : empty;
    m_jointRadius = jointDisplayRadius(content);
    const Eigen::AlignedBox3d box = restModelBounds(content);
    const double size = box.isEmpty() ? 1.8 : std::max(box.sizes().maxCoeff(), 1e-6);
    // A humanoid in metres gets 1 m major lines, one in centimetres 100, in millimetres 1000.
    m_gridUnit = std::pow(10.0, std::round(std::log10(size / 1.8)));
    for (ViewKind view : kViews) {
        camera(view).setSceneRadius(box.isEmpty() ? 1.0 : 0.5 * box.sizes().norm());
        updateViewDecorations(view);
    }
}

void ViewportScene::updateSkeleton()
{
    if (!m_document) {
        m_skeleton->update(Rig{}, {}, {}, m_jointRadius);
        return;
    }
    m_skeleton->update(m_document->rig(), m_state->selectedJoints(), m_state->hoveredJoint(),
                       m_jointRadius);
}

void ViewportScene::updateSurface()
{
    // Hidden groups (the MS3D flag the Groups panel sets) leave the surface in every mode.
    if (m_document)
        m_mesh->setHiddenFaces(hiddenFaces(m_document->content()));
    if (m_state->shadingMode() != ShadingMode::Textured || !m_document) {
        m_surfaceStale = true;
        return;
    }
    if (!m_mesh->isEmpty() && !m_mesh->canDrawTextured()) {
        reportSolidFallback();
        m_surfaceStale = false;
        return;
    }
    SurfaceData data = buildSurfaceData(m_document->content(), m_document->filePath(), m_textures);
    // The drawn mesh has not caught up with the document yet (its change comes next): build
    // then, never parts that index past the buffers.
    m_surfaceStale = data.faces != m_mesh->triangleCount();
    if (m_surfaceStale)
        return;
    m_mesh->setCornerUvs(data.uvs);
    m_mesh->setSurfaceTextures(data.images);
    m_mesh->setSurfaceParts(data.parts);
    const QStringList problems = m_textures.takeProblems();
    // Queued: the first build runs while the views are being made, before anyone listens.
    if (!problems.isEmpty())
        QTimer::singleShot(0, this, [this, problems] { Q_EMIT textureProblems(problems); });
}

std::size_t ViewportScene::oneSidedTriangleCount() const
{
    return m_mesh->oneSidedTriangleCount();
}

void ViewportScene::setOneSidedDrawing(bool allowed)
{
    m_mesh->setOneSidedDrawing(allowed);
}

int ViewportScene::texturedPartCount() const
{
    return m_state->shadingMode() == ShadingMode::Textured ? m_mesh->surfacePartCount() : 0;
}

void ViewportScene::updateGizmos()
{
    for (ViewKind view : kViews)
        m_gizmos->update(*m_state, view, gizmoView(view));
    m_frameGraph->setOverlayEnabled(m_gizmos->hasContent());
}

void ViewportScene::updateGizmos(ViewKind view)
{
    m_gizmos->update(*m_state, view, gizmoView(view));
    m_frameGraph->setOverlayEnabled(m_gizmos->hasContent());
}

void ViewportScene::reportSolidFallback()
{
    // The textured mode needs the per-corner layout, which a mesh above the soup limit does not
    // have (it would take three times the memory): say so rather than look as if it worked.
    const QString message =
        tr("Textured shading draws meshes of up to %L1 triangles; this one has %L2, so it is "
           "shown solid.")
            .arg(qulonglong(MeshEntity::kSoupTriangleLimit))
            .arg(qulonglong(m_mesh->triangleCount()));
    QTimer::singleShot(0, this, [this, message] { Q_EMIT textureProblems({message}); });
}

void ViewportScene::updateShading()
{
    const ShadingMode mode = m_state->shadingMode();
    if (mode == ShadingMode::Textured && m_surfaceStale)
        updateSurface();
    else if (mode == ShadingMode::Textured && !m_mesh->isEmpty() && !m_mesh->canDrawTextured())
        reportSolidFallback();
    m_mesh->setShading(mode);
    // The wireframe fills depth with the (invisible) surface to dim its hidden lines; the
    // skeleton must still show through it, as in X-ray.
    m_frameGraph->setSkeletonOnTop(m_bonesInFront || mode == ShadingMode::XRay ||
                                   mode == ShadingMode::Wireframe);
}

// --- Layout -----------------------------------------------------------------------------------

void ViewportScene::showQuad()
{
    m_maximised.reset();
    relayout();
}

void ViewportScene::maximise(ViewKind view)
{
    m_maximised = view;
    relayout();
}

bool ViewportScene::isVisible(ViewKind view) const
{
    return !m_maximised || *m_maximised == view;
}

QRect ViewportScene::viewRect(ViewKind view) const
{
    return isVisible(view) ? m_rects[viewIndex(view)] : QRect();
}

std::optional<ViewKind> ViewportScene::viewAt(const QPointF &windowPos) const
{
    for (ViewKind view : kViews) {
        const QRect r = viewRect(view);
        if (!r.isEmpty() && QRectF(r).contains(windowPos))
            return view;
    }
    return std::nullopt;
}

void ViewportScene::relayout()
{
    const int w = std::max(m_window->width(), 2);
    const int h = std::max(m_window->height(), 2);
    const int left = (w - kGapPx) / 2;
    const int top = (h - kGapPx) / 2;
    // MilkShape's arrangement: front | side over top | perspective.
    m_rects[viewIndex(ViewKind::Front)] = QRect(0, 0, left, top);
    m_rects[viewIndex(ViewKind::Side)] = QRect(left + kGapPx, 0, w - left - kGapPx, top);
    m_rects[viewIndex(ViewKind::Top)] = QRect(0, top + kGapPx, left, h - top - kGapPx);
    m_rects[viewIndex(ViewKind::Perspective)] =
        QRect(left + kGapPx, top + kGapPx, w - left - kGapPx, h - top - kGapPx);
    if (m_maximised)
        m_rects[viewIndex(*m_maximised)] = QRect(0, 0, w, h);
    for (ViewKind view : kViews) {
        const QRect r = m_rects[viewIndex(view)];
        m_frameGraph->setViewRect(view,
                                  QRectF(double(r.x()) / w, double(r.y()) / h,
                                         double(r.width()) / w, double(r.height()) / h),
                                  isVisible(view));
        cameraChanged(view);
    }
}

// --- Cameras ----------------------------------------------------------------------------------

double ViewportScene::aspect(ViewKind view) const
{
    const QRect r = m_rects[viewIndex(view)];
    return r.height() > 0 ? double(r.width()) / r.height() : 1.0;
}

Eigen::Matrix4d ViewportScene::viewProjection(ViewKind view) const
{
    return camera(view).viewProjection(aspect(view));
}

GizmoView ViewportScene::gizmoView(ViewKind view) const
{
    const QRect r = m_rects[viewIndex(view)];
    GizmoView g;
    g.viewProjection = viewProjection(view);
    g.size = Eigen::Vector2d(std::max(r.width(), 1), std::max(r.height(), 1));
    return g;
}

void ViewportScene::cameraChanged(ViewKind view)
{
    const ViewCamera &cam = camera(view);
    const QuadFrameGraph::View &nodes = m_frameGraph->view(view);
    Qt3DRender::QCamera *qcam = nodes.camera;
    qcam->lens()->setProjectionMatrix(toQt(cam.projectionMatrix(aspect(view))));
    qcam->setUpVector(toQt(cam.up()));
    qcam->setPosition(toQt(cam.eye()));
    qcam->setViewCenter(toQt(cam.target()));

    const QRect r = m_rects[viewIndex(view)];
    QMatrix4x4 hud;
    hud.ortho(0.0f, float(std::max(r.width(), 1)), -float(std::max(r.height(), 1)), 0.0f, -1.0f,
              1.0f);
    nodes.hudCamera->lens()->setProjectionMatrix(hud);
    updateViewDecorations(view);
    if (m_input)
        m_input->cameraMoved(view);
}

void ViewportScene::updateViewDecorations(ViewKind view)
{
    const int i = viewIndex(view);
    const QRect r = m_rects[i];
    m_grids[i]->update(camera(view), aspect(view), std::max(r.height(), 1), m_gridUnit);
    m_grids[i]->setEnabled(m_gridVisible);
    m_huds[i]->update(camera(view), r.size());
    updateCursorMark(view);
    if (m_gizmos)
        updateGizmos(view);
}

void ViewportScene::updateCursorMark(ViewKind view)
{
    const QRect r = m_rects[viewIndex(view)];
    const Eigen::Vector4d clip = viewProjection(view) * m_state->cursor3d().homogeneous();
    const bool inFront = clip.w() > 1e-9;
    const Eigen::Vector3d ndc =
        inFront ? Eigen::Vector3d(clip.head<3>() / clip.w()) : Eigen::Vector3d::Zero();
    const QPointF pixel((ndc.x() * 0.5 + 0.5) * r.width(), (0.5 - ndc.y() * 0.5) * r.height());
    m_huds[viewIndex(view)]->setCursorMark(pixel, inFront && isVisible(view));
}

void ViewportScene::frameBox(const Eigen::AlignedBox3d &box, std::optional<ViewKind> only)
{
    if (box.isEmpty())
        return;
    double orthoHalfHeight = 0.0;
    for (ViewKind view : kViews) {
        if (only && *only != view)
            continue;
        camera(view).frame(box, aspect(view));
        if (camera(view).isOrthographic() && isVisible(view))
            orthoHalfHeight = std::max(orthoHalfHeight, camera(view).orthoHalfHeight());
    }
    // Framing every view at once gives the orthographic views one scale, like the views of a
    // technical drawing: a pivot dragged in one view moves as far on screen in the others.
    if (!only && orthoHalfHeight > 0.0) {
        for (ViewKind view : kViews) {
            if (camera(view).isOrthographic() && isVisible(view))
                camera(view).setOrthoHalfHeight(orthoHalfHeight);
        }
    }
    for (ViewKind view : kViews) {
        if (!only || *only == view)
            cameraChanged(view);
    }
}

Eigen::AlignedBox3d ViewportScene::modelBounds() const
{
    Eigen::AlignedBox3d box = m_mesh->bounds();
    if (m_document) {
        for (const Eigen::Matrix4d &w : m_document->rig().posedWorldMatrices())
            box.extend(Eigen::Vector3d(w.topRightCorner<3, 1>()));
    }
    if (box.isEmpty())
        box = Eigen::AlignedBox3d(Eigen::Vector3d(-0.4, 0.0, -0.2), Eigen::Vector3d(0.4, 1.8, 0.2));
    box.extend(box.min() - Eigen::Vector3d::Constant(m_jointRadius));
    box.extend(box.max() + Eigen::Vector3d::Constant(m_jointRadius));
    return box;
}

Eigen::AlignedBox3d ViewportScene::selectionBounds() const
{
    Eigen::AlignedBox3d box;
    if (!m_document)
        return box;
    const Rig &rig = m_document->rig();
    const std::vector<Eigen::Matrix4d> world = rig.posedWorldMatrices();
    for (JointId id : m_state->selectedJoints()) {
        const int index = rig.indexOf(id);
        if (index >= 0 && index < int(world.size()))
            box.extend(Eigen::Vector3d(world[index].topRightCorner<3, 1>()));
    }
    if (box.isEmpty())
        return box;
    // A single joint still gets a neighbourhood worth looking at: a tenth of the model.
    const double pad = std::max(6.0 * m_jointRadius, 0.1 * modelBounds().sizes().maxCoeff());
    box.extend(box.min() - Eigen::Vector3d::Constant(pad));
    box.extend(box.max() + Eigen::Vector3d::Constant(pad));
    return box;
}

void ViewportScene::noteNavigation()
{
    m_mesh->setNavigating(true);
    m_navigationTimer->start();
}

// --- Display options --------------------------------------------------------------------------

void ViewportScene::setGridVisible(bool visible)
{
    m_gridVisible = visible;
    for (GridEntity *grid : m_grids)
        grid->setEnabled(visible);
}

void ViewportScene::setBonesVisible(bool visible)
{
    m_bonesVisible = visible;
    m_skeleton->setSkeletonVisible(visible);
}

void ViewportScene::setBonesInFront(bool inFront)
{
    m_bonesInFront = inFront;
    updateShading();
}

void ViewportScene::setMeshVisible(bool visible)
{
    m_meshVisible = visible;
    m_mesh->setMeshVisible(visible);
}

void ViewportScene::retranslate()
{
    for (ViewKind view : kViews)
        m_huds[viewIndex(view)]->setTitle(viewTitle(view));
}

void ViewportScene::setHoverLabel(ViewKind view, const QString &text, const QPointF &pixel)
{
    for (ViewKind v : kViews)
        m_huds[viewIndex(v)]->setHoverLabel(v == view ? text : QString(), pixel);
}

// --- Capture ----------------------------------------------------------------------------------

QImage ViewportScene::captureNext(int timeoutMs, const std::function<void()> &action,
                                  const QRect &region)
{
    QElapsedTimer timer;
    timer.start();
    // Nothing is drawn before the window is exposed (shown and mapped).
    while (!m_window->isExposed() && timer.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    if (!m_window->isExposed())
        return {};

    Qt3DRender::QRenderCaptureReply *reply = region.isValid()
                                                 ? m_frameGraph->capture()->requestCapture(region)
                                                 : m_frameGraph->capture()->requestCapture();
    if (action) {
        m_window->holdFrames(true);
        action();
        m_window->holdFrames(false);
    }
    // Frame after frame until the capture comes back (the frame that draws it, then the one
    // that delivers it); each frame waits for the render thread, so this does not spin.
    while (!reply->isComplete() && timer.elapsed() < timeoutMs) {
        m_window->requestFrame();
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    }
    QImage image;
    if (reply->isComplete())
        image = reply->image().convertToFormat(QImage::Format_RGB32);
    reply->deleteLater();
    return image;
}

QImage ViewportScene::capture(int timeoutMs)
{
    // Qt3D compiles a shader, uploads a texture or a buffer in the frame that first needs it and
    // draws with it from the next one, so the first frame after a change can miss parts. A
    // frame equal to the one before it is complete.
    QElapsedTimer timer;
    timer.start();
    // A textured draw is left out until its texture is uploaded: wait for them first.
    while (!m_mesh->surfaceReady() && timer.elapsed() < timeoutMs)
        captureNext(std::max(1, timeoutMs - int(timer.elapsed())));
    QImage previous = captureNext(timeoutMs);
    while (!previous.isNull()) {
        const int remaining = timeoutMs - int(timer.elapsed());
        if (remaining <= 0)
            break;
        QImage image = captureNext(remaining);
        if (image.isNull() || image == previous)
            break;
        previous = std::move(image);
    }
    return previous;
}

} // namespace marionette
