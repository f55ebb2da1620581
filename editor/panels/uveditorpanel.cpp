#include "uveditorpanel.h"

#include "uvcanvas.h"

#include "editor/application/editorstate.h"
#include "editor/application/modellingcontroller.h"
#include "model/document.h"
#include "model/meshproperties.h"
#include "model/modelling/uvoperations.h"

#include <QButtonGroup>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QRadioButton>
#include <QVBoxLayout>

namespace marionette {

UvEditorPanel::UvEditorPanel(EditorState *state, ModellingController *modelling, QWidget *parent)
    : QWidget(parent), m_state(state), m_modelling(modelling)
{
    setObjectName(QStringLiteral("uvEditorPanel"));
    auto *layout = new QVBoxLayout(this);
    auto *modes = new QHBoxLayout;
    m_move = new QRadioButton(this);
    m_move->setObjectName(QStringLiteral("uvMove"));
    m_scale = new QRadioButton(this);
    m_scale->setObjectName(QStringLiteral("uvScale"));
    m_rotate = new QRadioButton(this);
    m_rotate->setObjectName(QStringLiteral("uvRotate"));
    m_move->setChecked(true);
    modes->addWidget(m_move);
    modes->addWidget(m_scale);
    modes->addWidget(m_rotate);
    modes->addStretch(1);
    layout->addLayout(modes);
    m_canvas = new UvCanvas(this);
    layout->addWidget(m_canvas, 1);
    m_info = new QLabel(this);
    m_info->setObjectName(QStringLiteral("uvInfo"));
    m_info->setWordWrap(true);
    layout->addWidget(m_info);

    connect(m_move, &QRadioButton::toggled, this, [this](bool on) {
        if (on)
            m_canvas->setMode(UvCanvas::Mode::Move);
    });
    connect(m_scale, &QRadioButton::toggled, this, [this](bool on) {
        if (on)
            m_canvas->setMode(UvCanvas::Mode::Scale);
    });
    connect(m_rotate, &QRadioButton::toggled, this, [this](bool on) {
        if (on)
            m_canvas->setMode(UvCanvas::Mode::Rotate);
    });
    auto corners = [this] {
        return cornersOfFaces(m_state->document()->content(), m_modelling->selectedFaces());
    };
    connect(m_canvas, &UvCanvas::moved, this, [this, corners](const Eigen::Vector2d &delta) {
        m_modelling->apply(moveUvs(m_state->document()->content(), corners(), delta));
    });
    connect(m_canvas, &UvCanvas::scaled, this, [this, corners](const Eigen::Vector2d &factors) {
        m_modelling->apply(scaleUvs(m_state->document()->content(), corners(), factors));
    });
    connect(m_canvas, &UvCanvas::rotated, this, [this, corners](double radians) {
        m_modelling->apply(rotateUvs(m_state->document()->content(), corners(), radians));
    });
    if (Document *document = state->document())
        connect(document, &Document::changed, this, &UvEditorPanel::documentChanged);
    connect(state, &EditorState::selectionModeChanged, this, &UvEditorPanel::refresh);
    retranslateUi();
    refresh();
}

void UvEditorPanel::documentChanged(const ChangeEvent &event)
{
    if (event.isEverything())
        m_textures.clear();
    if (event.isEverything() ||
        event.touchesAny(ChangeEvent::Selection | ChangeEvent::MeshTopology |
                         ChangeEvent::Materials))
        refresh();
}

void UvEditorPanel::refresh()
{
    const Document *document = m_state->document();
    std::vector<std::array<Eigen::Vector2d, 3>> triangles;
    QImage image;
    QString info;
    if (document) {
        const DocumentContent &content = document->content();
        const Mesh &mesh = content.mesh;
        const std::vector<int> faces = m_modelling->selectedFaces();
        const bool hasUvs = mesh.has_halfedge_texcoords2D();
        for (int f : faces) {
            std::array<Eigen::Vector2d, 3> t{};
            int k = 0;
            for (const auto heh : mesh.fh_range(OpenMesh::FaceHandle(f))) {
                if (k < 3 && hasUvs) {
                    const OpenMesh::Vec2f uv = mesh.texcoord2D(heh);
                    t[k] = {uv[0], uv[1]};
                }
                ++k;
            }
            triangles.push_back(t);
        }
        // The image of the first selected face's material.
        const std::span<const int> faceGroup = meshprops::faceGroup(mesh);
        if (!faces.empty() && faces.front() < int(faceGroup.size())) {
            const int g = faceGroup[faces.front()];
            const int m =
                g >= 0 && g < int(content.groups.size()) ? content.groups[g].materialIndex : -1;
            if (m >= 0 && m < int(content.materials.size()) &&
                !content.materials[m].texture.isEmpty()) {
                const TextureLoad &load =
                    m_textures.texture(content.materials[m].texture, document->filePath());
                image = load.image;
                info = load.ok() ? QString() : load.error;
            }
        }
        if (faces.empty())
            info = tr("Select faces (Ctrl+3) to edit their texture coordinates.");
        else if (info.isEmpty())
            info = tr("%n faces: drag to move, scale or rotate their texture coordinates.", nullptr,
                      int(faces.size()));
    }
    m_textures.takeProblems(); // shown in the label, not the status bar
    m_canvas->setImage(image);
    m_canvas->setTriangles(std::move(triangles));
    m_info->setText(info);
}

void UvEditorPanel::retranslateUi()
{
    m_move->setText(tr("Move"));
    m_scale->setText(tr("Scale"));
    m_rotate->setText(tr("Rotate"));
    refresh();
}

void UvEditorPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

} // namespace marionette
