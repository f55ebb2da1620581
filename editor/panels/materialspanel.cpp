#include "materialspanel.h"

#include "editor/application/editorstate.h"
#include "editor/application/modellingcontroller.h"
#include "editor/application/userprompts.h"
#include "model/document.h"
#include "model/modelling/ms3dnamevalidator.h"
#include "model/modelling/texturelookup.h"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace marionette {

namespace {

std::array<float, 4> &colorSlot(Material &m, int slot)
{
    switch (slot) {
    case 0:
        return m.ambient;
    case 1:
        return m.diffuse;
    case 2:
        return m.specular;
    default:
        break;
    }
    return m.emissive;
}

QColor toColor(const std::array<float, 4> &c)
{
    auto f = [](float v) { return std::clamp(double(v), 0.0, 1.0); };
    return QColor::fromRgbF(float(f(c[0])), float(f(c[1])), float(f(c[2])), float(f(c[3])));
}

} // namespace

MaterialsPanel::MaterialsPanel(EditorState *state, ModellingController *modelling,
                               UserPrompts *prompts, QWidget *parent)
    : QWidget(parent), m_state(state), m_modelling(modelling), m_prompts(prompts)
{
    setObjectName(QStringLiteral("materialsPanel"));
    auto *layout = new QVBoxLayout(this);
    m_list = new QListWidget(this);
    m_list->setObjectName(QStringLiteral("materialsList"));
    layout->addWidget(m_list, 1);
    auto *row = new QHBoxLayout;
    m_add = new QPushButton(this);
    m_add->setObjectName(QStringLiteral("materialAdd"));
    m_remove = new QPushButton(this);
    m_remove->setObjectName(QStringLiteral("materialDelete"));
    row->addWidget(m_add);
    row->addWidget(m_remove);
    layout->addLayout(row);

    m_form = new QFormLayout;
    m_name = new QLineEdit(this);
    m_name->setObjectName(QStringLiteral("materialName"));
    auto *validator = new Ms3dNameValidator(Ms3dNameKind::Material, m_name);
    m_name->setValidator(validator);
    m_nameProblem = new QLabel(this);
    m_nameProblem->setWordWrap(true);
    m_nameProblem->setVisible(false);
    m_form->addRow(new QLabel(this), m_name);
    m_form->addRow(new QLabel(this), m_nameProblem);
    const char *colorNames[] = {"materialAmbient", "materialDiffuse", "materialSpecular",
                                "materialEmissive"};
    for (int slot = 0; slot < 4; ++slot) {
        m_colors[slot] = new QPushButton(this);
        m_colors[slot]->setObjectName(QLatin1String(colorNames[slot]));
        m_form->addRow(new QLabel(this), m_colors[slot]);
        connect(m_colors[slot], &QPushButton::clicked, this, [this, slot] { chooseColor(slot); });
    }
    m_shininess = new QDoubleSpinBox(this);
    m_shininess->setObjectName(QStringLiteral("materialShininess"));
    m_shininess->setRange(0.0, 128.0);
    m_shininess->setKeyboardTracking(false);
    m_transparency = new QDoubleSpinBox(this);
    m_transparency->setObjectName(QStringLiteral("materialTransparency"));
    m_transparency->setRange(0.0, 1.0);
    m_transparency->setSingleStep(0.05);
    m_transparency->setKeyboardTracking(false);
    m_form->addRow(new QLabel(this), m_shininess);
    m_form->addRow(new QLabel(this), m_transparency);
    auto fileRow = [this](QLabel *&label, QPushButton *&choose, QPushButton *&clear,
                          const char *name) {
        auto *box = new QHBoxLayout;
        label = new QLabel(this);
        label->setObjectName(QLatin1String(name));
        label->setTextInteractionFlags(Qt::TextSelectableByMouse);
        label->setMinimumWidth(80);
        choose = new QPushButton(this);
        choose->setObjectName(QLatin1String(name) + QLatin1String("Choose"));
        clear = new QPushButton(this);
        clear->setObjectName(QLatin1String(name) + QLatin1String("Clear"));
        box->addWidget(label, 1);
        box->addWidget(choose);
        box->addWidget(clear);
        m_form->addRow(new QLabel(this), box);
    };
    fileRow(m_texture, m_chooseTexture, m_clearTexture, "materialTexture");
    fileRow(m_alphaMap, m_chooseAlpha, m_clearAlpha, "materialAlphaMap");
    layout->addLayout(m_form);

    connect(m_list, &QListWidget::currentRowChanged, this, &MaterialsPanel::showCurrent);
    connect(m_add, &QPushButton::clicked, this, &MaterialsPanel::addMaterial);
    connect(m_remove, &QPushButton::clicked, this, &MaterialsPanel::removeMaterial);
    connect(m_name, &QLineEdit::textEdited, this, [this, validator](const QString &text) {
        const QString problem = validator->problem(text);
        m_nameProblem->setText(problem);
        m_nameProblem->setVisible(!problem.isEmpty());
    });
    connect(m_name, &QLineEdit::editingFinished, this, [this] {
        const Material *m = current();
        if (m_updating || !m || m_name->text() == m->name)
            return;
        if (!m_modelling->apply(
                renameMaterial(m_state->document()->content(), currentMaterial(), m_name->text())))
            showCurrent();
    });
    connect(m_shininess, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        const Material *m = current();
        if (m_updating || !m)
            return;
        Material values = *m;
        values.shininess = float(value);
        applyValues(values);
    });
    connect(m_transparency, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        const Material *m = current();
        if (m_updating || !m)
            return;
        Material values = *m;
        values.transparency = float(value);
        applyValues(values);
    });
    connect(m_chooseTexture, &QPushButton::clicked, this,
            [this] { chooseTexture(TextureSlot::Texture); });
    connect(m_clearTexture, &QPushButton::clicked, this,
            [this] { clearTexture(TextureSlot::Texture); });
    connect(m_chooseAlpha, &QPushButton::clicked, this,
            [this] { chooseTexture(TextureSlot::AlphaMap); });
    connect(m_clearAlpha, &QPushButton::clicked, this,
            [this] { clearTexture(TextureSlot::AlphaMap); });
    if (Document *document = state->document())
        connect(document, &Document::changed, this, &MaterialsPanel::documentChanged);
    retranslateUi();
    rebuild();
}

int MaterialsPanel::currentMaterial() const
{
    return m_list->currentRow();
}

void MaterialsPanel::setCurrentMaterial(int material)
{
    m_list->setCurrentRow(material);
}

const Material *MaterialsPanel::current() const
{
    const Document *document = m_state->document();
    const int m = currentMaterial();
    if (!document || m < 0 || m >= int(document->content().materials.size()))
        return nullptr;
    return &document->content().materials[m];
}

void MaterialsPanel::documentChanged(const ChangeEvent &event)
{
    if (event.isEverything() ||
        event.touchesAny(ChangeEvent::Materials | ChangeEvent::MeshTopology))
        rebuild();
}

void MaterialsPanel::rebuild()
{
    const int keep = currentMaterial();
    m_updating = true;
    m_list->clear();
    if (const Document *document = m_state->document()) {
        for (const Material &m : document->content().materials)
            m_list->addItem(m.name);
    }
    m_list->setCurrentRow(keep >= 0 && keep < m_list->count() ? keep : (m_list->count() ? 0 : -1));
    m_updating = false;
    showCurrent();
}

void MaterialsPanel::showCurrent()
{
    const Material *m = current();
    for (QWidget *w : std::initializer_list<QWidget *>{m_remove, m_name, m_shininess,
                                                       m_transparency, m_chooseTexture,
                                                       m_clearTexture, m_chooseAlpha, m_clearAlpha})
        w->setEnabled(m != nullptr);
    for (QPushButton *b : m_colors)
        b->setEnabled(m != nullptr);
    m_nameProblem->setVisible(false);
    if (!m) {
        m_name->clear();
        m_texture->clear();
        m_alphaMap->clear();
        return;
    }
    const bool was = m_updating;
    m_updating = true;
    // As in the Groups panel: a name MS3D cannot store shows as the storable one, with why.
    const QString problem = ms3dNameProblem(m->name, Ms3dNameKind::Material);
    m_name->setText(problem.isEmpty() ? m->name : storableMs3dName(m->name));
    m_nameProblem->setText(problem);
    m_nameProblem->setVisible(!problem.isEmpty());
    for (int slot = 0; slot < 4; ++slot) {
        Material copy = *m;
        const QColor c = toColor(colorSlot(copy, slot));
        m_colors[slot]->setStyleSheet(QStringLiteral("QPushButton { background: %1; color: %2; }")
                                          .arg(c.name(), c.lightnessF() > 0.5
                                                             ? QStringLiteral("black")
                                                             : QStringLiteral("white")));
    }
    m_shininess->setValue(m->shininess);
    m_transparency->setValue(m->transparency);
    const QString none = tr("(none)");
    m_texture->setText(m->texture.isEmpty() ? none : m->texture);
    m_alphaMap->setText(m->alphaMap.isEmpty() ? none : m->alphaMap);
    m_updating = was;
}

bool MaterialsPanel::applyValues(const Material &values)
{
    const bool ok =
        m_modelling->apply(setMaterial(m_state->document()->content(), currentMaterial(), values));
    if (!ok)
        showCurrent();
    return ok;
}

void MaterialsPanel::addMaterial()
{
    if (!m_state->document())
        return;
    if (m_modelling->apply(marionette::addMaterial(m_state->document()->content())))
        setCurrentMaterial(m_list->count() - 1);
}

void MaterialsPanel::removeMaterial()
{
    if (current())
        m_modelling->apply(deleteMaterial(m_state->document()->content(), currentMaterial()));
}

void MaterialsPanel::chooseColor(int slot)
{
    const Material *m = current();
    if (!m)
        return;
    Material values = *m;
    const QString titles[] = {tr("Ambient Colour"), tr("Diffuse Colour"), tr("Specular Colour"),
                              tr("Emissive Colour")};
    const QColor chosen = m_prompts->chooseColor(titles[slot], toColor(colorSlot(values, slot)));
    if (!chosen.isValid())
        return;
    colorSlot(values, slot) = {float(chosen.redF()), float(chosen.greenF()), float(chosen.blueF()),
                               float(chosen.alphaF())};
    applyValues(values);
}

void MaterialsPanel::chooseTexture(TextureSlot slot)
{
    if (!current())
        return;
    const Document *document = m_state->document();
    UserPrompts::FileRequest request;
    request.caption = slot == TextureSlot::Texture ? tr("Choose Texture") : tr("Choose Alpha Map");
    request.directory = QFileInfo(document->filePath()).absolutePath();
    request.nameFilters = {tr("Images (*.png *.jpg *.jpeg *.bmp *.tga *.gif)"),
                           tr("All files (*)")};
    const QString file = m_prompts->chooseFile(request);
    if (file.isEmpty())
        return;
    const QFileInfo info(file);
    if (!info.isFile()) {
        Q_EMIT m_modelling->message(
            info.isDir() ? tr("%1 is a folder, not an image: choose an image file.").arg(file)
                         : tr("%1 does not exist.").arg(file));
        return;
    }
    const TextureLoad load = loadTexture(file, QString());
    if (!load.ok()) {
        Q_EMIT m_modelling->message(load.error);
        return;
    }
    m_modelling->apply(setMaterialTexture(document->content(), currentMaterial(), slot, file,
                                          document->filePath()));
}

void MaterialsPanel::clearTexture(TextureSlot slot)
{
    if (current())
        m_modelling->apply(setMaterialTexture(m_state->document()->content(), currentMaterial(),
                                              slot, QString(), m_state->document()->filePath()));
}

void MaterialsPanel::retranslateUi()
{
    m_add->setText(tr("New"));
    m_remove->setText(tr("Delete"));
    auto label = [this](QWidget *field, const QString &text) {
        if (QWidget *l = m_form->labelForField(field))
            l->setProperty("text", text);
    };
    label(m_name, tr("Name"));
    const QString names[] = {tr("Ambient"), tr("Diffuse"), tr("Specular"), tr("Emissive")};
    for (int slot = 0; slot < 4; ++slot) {
        label(m_colors[slot], names[slot]);
        m_colors[slot]->setText(tr("Choose…"));
    }
    label(m_shininess, tr("Shininess"));
    label(m_transparency, tr("Opacity"));
    m_transparency->setToolTip(tr("MS3D's transparency: 1 is opaque, 0 invisible"));
    m_chooseTexture->setText(tr("Choose…"));
    m_clearTexture->setText(tr("Clear"));
    m_chooseAlpha->setText(tr("Choose…"));
    m_clearAlpha->setText(tr("Clear"));
    // The rows holding a layout: their labels are found through the layout's row.
    for (int row = 0; row < m_form->rowCount(); ++row) {
        QLayoutItem *field = m_form->itemAt(row, QFormLayout::FieldRole);
        QLayoutItem *labelItem = m_form->itemAt(row, QFormLayout::LabelRole);
        if (!field || !labelItem || !field->layout() || !labelItem->widget())
            continue;
        const bool texture = field->layout()->indexOf(m_texture) >= 0;
        labelItem->widget()->setProperty("text", texture ? tr("Texture") : tr("Alpha map"));
    }
}

void MaterialsPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

} // namespace marionette
