#include "groupspanel.h"

#include "editor/application/editorstate.h"
#include "editor/application/modellingcontroller.h"
#include "model/document.h"
#include "model/meshproperties.h"
#include "model/modelling/groupoperations.h"
#include "model/modelling/ms3dnamevalidator.h"
#include "model/selection/documentselection.h"

#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace marionette {

namespace {

enum Column { kName, kTriangles, kMaterial, kVisible, kColumns };

} // namespace

GroupsPanel::GroupsPanel(EditorState *state, ModellingController *modelling, QWidget *parent)
    : QWidget(parent), m_state(state), m_modelling(modelling)
{
    setObjectName(QStringLiteral("groupsPanel"));
    auto *layout = new QVBoxLayout(this);
    m_list = new QTreeWidget(this);
    m_list->setObjectName(QStringLiteral("groupsList"));
    m_list->setColumnCount(kColumns);
    m_list->setRootIsDecorated(false);
    m_list->setUniformRowHeights(true);
    m_list->header()->setStretchLastSection(false);
    m_list->header()->setSectionResizeMode(kName, QHeaderView::Stretch);
    layout->addWidget(m_list, 1);

    m_form = new QFormLayout;
    m_name = new QLineEdit(this);
    m_name->setObjectName(QStringLiteral("groupName"));
    auto *validator = new Ms3dNameValidator(Ms3dNameKind::Group, m_name);
    m_name->setValidator(validator);
    m_nameProblem = new QLabel(this);
    m_nameProblem->setObjectName(QStringLiteral("groupNameProblem"));
    m_nameProblem->setWordWrap(true);
    m_nameProblem->setVisible(false);
    m_material = new QComboBox(this);
    m_material->setObjectName(QStringLiteral("groupMaterial"));
    m_comment = new QLineEdit(this);
    m_comment->setObjectName(QStringLiteral("groupComment"));
    m_form->addRow(new QLabel(this), m_name);
    m_form->addRow(new QLabel(this), m_nameProblem);
    m_form->addRow(new QLabel(this), m_material);
    m_form->addRow(new QLabel(this), m_comment);
    layout->addLayout(m_form);

    auto *buttons = new QGridLayout;
    auto button = [this](const char *name) {
        auto *b = new QPushButton(this);
        b->setObjectName(QLatin1String(name));
        return b;
    };
    m_select = button("groupSelect");
    m_regroup = button("groupRegroup");
    m_split = button("groupSplit");
    m_duplicate = button("groupDuplicate");
    m_delete = button("groupDelete");
    buttons->addWidget(m_select, 0, 0);
    buttons->addWidget(m_regroup, 0, 1);
    buttons->addWidget(m_split, 0, 2);
    buttons->addWidget(m_duplicate, 1, 0);
    buttons->addWidget(m_delete, 1, 1);
    layout->addLayout(buttons);

    connect(m_list, &QTreeWidget::currentItemChanged, this, &GroupsPanel::showCurrent);
    connect(m_list, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem *item, int column) {
        if (m_updating || column != kVisible || !m_state->document())
            return;
        const int group = m_list->indexOfTopLevelItem(item);
        m_modelling->apply(setGroupHidden(m_state->document()->content(), group,
                                          item->checkState(kVisible) != Qt::Checked));
    });
    connect(m_list, &QTreeWidget::itemDoubleClicked, this, &GroupsPanel::selectGroupFaces);
    connect(m_name, &QLineEdit::textEdited, this, [this, validator](const QString &text) {
        const QString problem = validator->problem(text);
        m_nameProblem->setText(problem);
        m_nameProblem->setVisible(!problem.isEmpty());
    });
    connect(m_name, &QLineEdit::editingFinished, this, &GroupsPanel::rename);
    connect(m_comment, &QLineEdit::editingFinished, this, &GroupsPanel::setComment);
    connect(m_material, &QComboBox::activated, this, &GroupsPanel::setMaterial);
    connect(m_select, &QPushButton::clicked, this, &GroupsPanel::selectGroupFaces);
    connect(m_regroup, &QPushButton::clicked, this, &GroupsPanel::regroup);
    connect(m_split, &QPushButton::clicked, this, &GroupsPanel::split);
    connect(m_duplicate, &QPushButton::clicked, this, &GroupsPanel::duplicate);
    connect(m_delete, &QPushButton::clicked, this, &GroupsPanel::remove);
    if (Document *document = state->document())
        connect(document, &Document::changed, this, &GroupsPanel::documentChanged);
    retranslateUi();
    rebuild();
}

int GroupsPanel::currentGroup() const
{
    return m_list->indexOfTopLevelItem(m_list->currentItem());
}

void GroupsPanel::setCurrentGroup(int group)
{
    m_list->setCurrentItem(m_list->topLevelItem(group));
}

void GroupsPanel::documentChanged(const ChangeEvent &event)
{
    if (event.isEverything() ||
        event.touchesAny(ChangeEvent::Materials | ChangeEvent::MeshTopology))
        rebuild();
}

void GroupsPanel::rebuild()
{
    const Document *document = m_state->document();
    const int keep = currentGroup();
    m_updating = true;
    // Items are updated in place, not cleared: a Visible tick rebuilds the list from inside the
    // item's own change signal, and must not delete the item under it.
    const int rows = document ? int(document->content().groups.size()) : 0;
    while (m_list->topLevelItemCount() > rows)
        delete m_list->takeTopLevelItem(m_list->topLevelItemCount() - 1);
    m_material->clear();
    if (document) {
        const DocumentContent &content = document->content();
        std::vector<int> counts(content.groups.size(), 0);
        for (int g : meshprops::faceGroup(content.mesh)) {
            if (g >= 0 && g < int(counts.size()))
                ++counts[g];
        }
        const QLocale locale;
        for (size_t g = 0; g < content.groups.size(); ++g) {
            const MeshGroup &group = content.groups[g];
            QTreeWidgetItem *item = g < size_t(m_list->topLevelItemCount())
                                        ? m_list->topLevelItem(int(g))
                                        : new QTreeWidgetItem(m_list);
            item->setText(kName, group.name);
            item->setText(kTriangles, locale.toString(counts[g]));
            item->setTextAlignment(kTriangles, Qt::AlignRight | Qt::AlignVCenter);
            const int m = group.materialIndex;
            item->setText(kMaterial, m >= 0 && m < int(content.materials.size())
                                         ? content.materials[m].name
                                         : tr("(none)"));
            item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
            item->setCheckState(kVisible, group.flags & kGroupHidden ? Qt::Unchecked : Qt::Checked);
            item->setToolTip(kName, group.comment);
        }
        m_material->addItem(tr("(none)"), -1);
        for (size_t m = 0; m < content.materials.size(); ++m)
            m_material->addItem(content.materials[m].name, int(m));
    }
    for (int c = kTriangles; c < kColumns; ++c)
        m_list->resizeColumnToContents(c);
    if (keep >= 0 && keep < m_list->topLevelItemCount())
        m_list->setCurrentItem(m_list->topLevelItem(keep));
    else if (m_list->topLevelItemCount() > 0)
        m_list->setCurrentItem(m_list->topLevelItem(0));
    m_updating = false;
    showCurrent();
}

void GroupsPanel::showCurrent()
{
    const Document *document = m_state->document();
    const int g = currentGroup();
    const bool valid = document && g >= 0 && g < int(document->content().groups.size());
    for (QWidget *w : std::initializer_list<QWidget *>{m_name, m_material, m_comment, m_select,
                                                       m_split, m_duplicate, m_delete})
        w->setEnabled(valid);
    m_nameProblem->setVisible(false);
    if (!valid) {
        m_name->clear();
        m_comment->clear();
        return;
    }
    const MeshGroup &group = document->content().groups[g];
    const bool was = m_updating;
    m_updating = true;
    // An imported name MS3D cannot store: the field offers the storable one (Enter renames to
    // it) and says why; the validator would refuse every keystroke on the old one.
    const QString problem = ms3dNameProblem(group.name, Ms3dNameKind::Group);
    m_name->setText(problem.isEmpty() ? group.name : storableMs3dName(group.name));
    m_nameProblem->setText(problem);
    m_nameProblem->setVisible(!problem.isEmpty());
    m_comment->setText(group.comment);
    m_material->setCurrentIndex(std::max(0, m_material->findData(group.materialIndex)));
    m_updating = was;
}

void GroupsPanel::rename()
{
    const Document *document = m_state->document();
    const int g = currentGroup();
    if (m_updating || !document || g < 0 || g >= int(document->content().groups.size()) ||
        m_name->text() == document->content().groups[g].name)
        return;
    // An empty or blank name is never accepted by the validator: say why, keep the old one.
    if (!m_modelling->apply(renameGroup(document->content(), g, m_name->text())))
        showCurrent();
}

void GroupsPanel::setComment()
{
    const Document *document = m_state->document();
    const int g = currentGroup();
    if (m_updating || !document || g < 0 || g >= int(document->content().groups.size()) ||
        m_comment->text() == document->content().groups[g].comment)
        return;
    if (!m_modelling->apply(setGroupComment(document->content(), g, m_comment->text())))
        showCurrent();
}

void GroupsPanel::setMaterial(int comboIndex)
{
    const Document *document = m_state->document();
    const int g = currentGroup();
    if (m_updating || !document || g < 0)
        return;
    m_modelling->apply(
        assignMaterial(document->content(), g, m_material->itemData(comboIndex).toInt()));
}

void GroupsPanel::selectGroupFaces()
{
    Document *document = m_state->document();
    const int g = currentGroup();
    if (!document || g < 0)
        return;
    // Hidden elements are never selected (and what is selected could be edited unseen).
    if (document->content().groups[g].flags & kGroupHidden) {
        Q_EMIT m_modelling->message(tr("The group is hidden: tick Visible to select its faces."));
        return;
    }
    m_state->setSelectionMode(SelectionMode::Faces);
    DocumentSelection::selectFaces(*document, facesOfGroup(document->content(), g),
                                   SelectionOp::Replace);
}

void GroupsPanel::regroup()
{
    if (!m_state->document())
        return;
    const std::vector<int> faces = m_modelling->selectedFaces();
    if (faces.empty()) {
        Q_EMIT m_modelling->message(tr("Select the faces of the new group first (Ctrl+3)."));
        return;
    }
    if (m_modelling->apply(regroupFaces(m_state->document()->content(), faces)))
        setCurrentGroup(m_list->topLevelItemCount() - 1);
}

void GroupsPanel::split()
{
    if (m_state->document() && currentGroup() >= 0)
        m_modelling->apply(splitGroup(m_state->document()->content(), currentGroup()));
}

void GroupsPanel::duplicate()
{
    if (m_state->document() && currentGroup() >= 0)
        m_modelling->apply(duplicateGroup(m_state->document()->content(), currentGroup()));
}

void GroupsPanel::remove()
{
    if (m_state->document() && currentGroup() >= 0)
        m_modelling->apply(deleteGroup(m_state->document()->content(), currentGroup()));
}

void GroupsPanel::retranslateUi()
{
    m_list->setHeaderLabels({tr("Group"), tr("Triangles"), tr("Material"), tr("Visible")});
    m_form->labelForField(m_name)->setProperty("text", tr("Name"));
    m_form->labelForField(m_material)->setProperty("text", tr("Material"));
    m_form->labelForField(m_comment)->setProperty("text", tr("Comment"));
    m_name->setToolTip(tr("At most 31 Latin-1 characters (what MS3D stores)"));
    m_select->setText(tr("Select"));
    m_select->setToolTip(tr("Select the group's faces"));
    m_regroup->setText(tr("Regroup"));
    m_regroup->setToolTip(tr("Make a new group of the selected faces"));
    m_split->setText(tr("Split"));
    m_split->setToolTip(tr("Split the group into its connected parts"));
    m_duplicate->setText(tr("Duplicate"));
    m_delete->setText(tr("Delete"));
    m_delete->setToolTip(tr("Delete the group with its faces"));
}

void GroupsPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        rebuild();
    }
    QWidget::changeEvent(event);
}

} // namespace marionette
