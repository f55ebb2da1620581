#include "editor/panels/weightspanel.h"

#include "editor/application/editorstate.h"
#include "editor/application/weightscontroller.h"
#include "model/document.h"
#include "model/meshproperties.h"
#include "model/selection/documentselection.h"
#include "model/weights/vertexgroups.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <map>

namespace marionette {

namespace {

/// Rows of the vertex-weights table: at most this many joints of the selection are listed.
constexpr int kMaxRows = 12;

QLabel *title(QWidget *parent)
{
    auto *label = new QLabel(parent);
    QFont font = label->font();
    font.setBold(true);
    label->setFont(font);
    return label;
}

} // namespace

WeightsPanel::WeightsPanel(EditorState *state, WeightsController *weights, QWidget *parent)
    : QWidget(parent), m_state(state), m_weights(weights), m_refresh(new QTimer(this))
{
    setObjectName(QStringLiteral("weightsPanel"));
    m_joint = new QLabel(this);
    m_joint->setObjectName(QStringLiteral("weightsJoint"));
    m_joint->setWordWrap(true);
    m_groupsTitle = title(this);
    m_weightLabel = new QLabel(this);
    m_assignWeight = new QDoubleSpinBox(this);
    m_assignWeight->setObjectName(QStringLiteral("assignWeight"));
    m_assignWeight->setRange(1.0, 100.0);
    m_assignWeight->setDecimals(0);
    m_assignWeight->setValue(100.0);
    m_assign = new QPushButton(this);
    m_assign->setObjectName(QStringLiteral("assignButton"));
    m_remove = new QPushButton(this);
    m_remove->setObjectName(QStringLiteral("removeButton"));
    m_selectAssigned = new QPushButton(this);
    m_selectAssigned->setObjectName(QStringLiteral("selectAssignedButton"));
    m_thresholdLabel = new QLabel(this);
    m_threshold = new QDoubleSpinBox(this);
    m_threshold->setObjectName(QStringLiteral("selectThreshold"));
    m_threshold->setRange(0.0, 99.0);
    m_threshold->setDecimals(0);
    m_selectionTitle = title(this);
    m_table = new QTableWidget(0, 3, this);
    m_table->setObjectName(QStringLiteral("vertexWeightsTable"));
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setMinimumHeight(110);
    m_toolsTitle = title(this);
    m_selectedOnly = new QCheckBox(this);
    m_selectedOnly->setObjectName(QStringLiteral("toolsSelectedOnly"));
    m_selectedOnly->setChecked(weights->selectedOnly());
    m_normalize = new QPushButton(this);
    m_quantize = new QPushButton(this);
    m_limit = new QPushButton(this);
    m_limitCount = new QSpinBox(this);
    m_limitCount->setRange(1, 4);
    m_limitCount->setValue(4);
    m_clean = new QPushButton(this);
    m_cleanThreshold = new QDoubleSpinBox(this);
    m_cleanThreshold->setRange(0.0, 50.0);
    m_cleanThreshold->setDecimals(1);
    m_cleanThreshold->setValue(2.5);
    m_smooth = new QPushButton(this);
    m_smoothPasses = new QSpinBox(this);
    m_smoothPasses->setRange(1, 100);
    m_smoothPasses->setValue(1);
    m_mirrorLeftToRight = new QPushButton(this);
    m_mirrorRightToLeft = new QPushButton(this);
    m_autoTitle = title(this);
    m_autoMethod = new QComboBox(this);
    m_autoMethod->setObjectName(QStringLiteral("autoWeightsMethod"));
    m_autoMethod->addItem(QString(), int(AutoWeightsMethod::Heat));
    m_autoMethod->addItem(QString(), int(AutoWeightsMethod::Envelope));
    m_autoSelectedJoints = new QCheckBox(this);
    m_autoSelectedJoints->setObjectName(QStringLiteral("autoWeightsSelectedJoints"));
    m_autoCompute = new QPushButton(this);
    m_autoCompute->setObjectName(QStringLiteral("autoWeightsButton"));
    m_normalize->setObjectName(QStringLiteral("normalizeButton"));
    m_quantize->setObjectName(QStringLiteral("quantizeButton"));
    m_limit->setObjectName(QStringLiteral("limitButton"));
    m_clean->setObjectName(QStringLiteral("cleanButton"));
    m_smooth->setObjectName(QStringLiteral("smoothButton"));
    m_mirrorLeftToRight->setObjectName(QStringLiteral("mirrorLeftToRightButton"));
    m_mirrorRightToLeft->setObjectName(QStringLiteral("mirrorRightToLeftButton"));

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_joint);
    layout->addWidget(m_groupsTitle);
    auto *groups = new QGridLayout;
    groups->addWidget(m_weightLabel, 0, 0);
    groups->addWidget(m_assignWeight, 0, 1);
    groups->addWidget(m_assign, 0, 2);
    groups->addWidget(m_remove, 0, 3);
    groups->addWidget(m_thresholdLabel, 1, 0);
    groups->addWidget(m_threshold, 1, 1);
    groups->addWidget(m_selectAssigned, 1, 2, 1, 2);
    layout->addLayout(groups);
    layout->addWidget(m_selectionTitle);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_toolsTitle);
    layout->addWidget(m_selectedOnly);
    auto *tools = new QGridLayout;
    tools->addWidget(m_normalize, 0, 0);
    tools->addWidget(m_quantize, 0, 1, 1, 2);
    tools->addWidget(m_limit, 1, 0);
    tools->addWidget(m_limitCount, 1, 1);
    tools->addWidget(m_clean, 2, 0);
    tools->addWidget(m_cleanThreshold, 2, 1);
    tools->addWidget(m_smooth, 3, 0);
    tools->addWidget(m_smoothPasses, 3, 1);
    tools->addWidget(m_mirrorLeftToRight, 4, 0);
    tools->addWidget(m_mirrorRightToLeft, 4, 1, 1, 2);
    layout->addLayout(tools);
    layout->addWidget(m_autoTitle);
    auto *automatic = new QGridLayout;
    automatic->addWidget(m_autoMethod, 0, 0);
    automatic->addWidget(m_autoCompute, 0, 1);
    automatic->addWidget(m_autoSelectedJoints, 1, 0, 1, 2);
    layout->addLayout(automatic);

    connect(m_assign, &QPushButton::clicked, this,
            [this] { m_weights->assignSelected(m_assignWeight->value() / 100.0); });
    connect(m_remove, &QPushButton::clicked, this, [this] { m_weights->removeSelected(); });
    connect(m_selectAssigned, &QPushButton::clicked, m_weights, &WeightsController::selectAssigned);
    connect(m_threshold, &QDoubleSpinBox::valueChanged, this,
            [this](double percent) { m_state->setWeightThreshold(percent / 100.0); });
    connect(m_selectedOnly, &QCheckBox::toggled, m_weights, &WeightsController::setSelectedOnly);
    connect(m_normalize, &QPushButton::clicked, m_weights, &WeightsController::normalizeAll);
    connect(m_quantize, &QPushButton::clicked, m_weights, &WeightsController::quantize);
    connect(m_limit, &QPushButton::clicked, this,
            [this] { m_weights->limitTotal(m_limitCount->value()); });
    connect(m_clean, &QPushButton::clicked, this,
            [this] { m_weights->clean(m_cleanThreshold->value() / 100.0); });
    connect(m_smooth, &QPushButton::clicked, this,
            [this] { m_weights->smooth(m_smoothPasses->value()); });
    connect(m_mirrorLeftToRight, &QPushButton::clicked, this,
            [this] { m_weights->mirror(MirrorDirection::LeftToRight); });
    connect(m_mirrorRightToLeft, &QPushButton::clicked, this,
            [this] { m_weights->mirror(MirrorDirection::RightToLeft); });
    connect(m_table, &QTableWidget::cellChanged, this, &WeightsPanel::onCellChanged);
    connect(m_autoCompute, &QPushButton::clicked, this, [this] {
        m_weights->autoWeights(AutoWeightsMethod(m_autoMethod->currentData().toInt()),
                               m_autoSelectedJoints->isChecked(), window());
    });

    // Brush strokes change weights many times a second: the table follows when they pause.
    m_refresh->setSingleShot(true);
    m_refresh->setInterval(120);
    connect(m_refresh, &QTimer::timeout, this, &WeightsPanel::refreshTable);
    connect(state, &EditorState::selectionChanged, this, &WeightsPanel::refreshJoint);
    if (Document *document = state->document())
        connect(document, &Document::changed, this, &WeightsPanel::onDocumentChanged);
    retranslateUi();
}

void WeightsPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void WeightsPanel::retranslateUi()
{
    m_groupsTitle->setText(tr("Vertex group of the current joint"));
    m_weightLabel->setText(tr("Weight"));
    m_assignWeight->setSuffix(tr(" %"));
    m_assign->setText(tr("Assign"));
    m_assign->setToolTip(tr("Give the selected vertices to the current joint with this weight"));
    m_remove->setText(tr("Remove"));
    m_remove->setToolTip(tr("Take the selected vertices away from the current joint"));
    m_thresholdLabel->setText(tr("Above"));
    m_threshold->setSuffix(tr(" %"));
    m_selectAssigned->setText(tr("Select Assigned"));
    m_selectAssigned->setToolTip(
        tr("Select the vertices the current joint moves with more than this weight"));
    m_table->setHorizontalHeaderLabels({tr("Joint"), tr("Vertices"), tr("Weight")});
    m_toolsTitle->setText(tr("Weight tools"));
    m_selectedOnly->setText(tr("Only the selected vertices"));
    m_normalize->setText(tr("Normalize"));
    m_quantize->setText(tr("Quantize to %"));
    m_limit->setText(tr("Limit total to"));
    m_clean->setText(tr("Clean below"));
    m_cleanThreshold->setSuffix(tr(" %"));
    m_smooth->setText(tr("Smooth"));
    m_smoothPasses->setSuffix(tr(" passes"));
    m_mirrorLeftToRight->setText(tr("Mirror l_ → r_"));
    m_mirrorRightToLeft->setText(tr("Mirror r_ → l_"));
    m_autoTitle->setText(tr("Automatic weights"));
    m_autoMethod->setItemText(0, tr("Bone heat"));
    m_autoMethod->setItemText(1, tr("Envelope"));
    m_autoMethod->setToolTip(tr("Bone heat follows the surface (Pinocchio, Blender); envelope "
                                "goes by the distance to each bone"));
    m_autoSelectedJoints->setText(tr("Only for the selected joints"));
    m_autoCompute->setText(tr("Compute"));
    m_autoCompute->setToolTip(tr("Weight the vertices (all, or the selected ones when the tools "
                                 "work on the selection) from the skeleton; one undo step"));
    refreshJoint();
}

void WeightsPanel::onDocumentChanged(const ChangeEvent &event)
{
    if (event.touchesAny(ChangeEvent::Weights | ChangeEvent::Selection | ChangeEvent::MeshTopology |
                         ChangeEvent::Hierarchy | ChangeEvent::JointNames))
        m_refresh->start();
}

void WeightsPanel::refreshJoint()
{
    const Document *document = m_state->document();
    const RigJoint *joint = document ? document->rig().joint(m_state->currentJoint()) : nullptr;
    if (!joint)
        m_joint->setText(tr("No current joint: select one in the Skeleton panel or a view."));
    else
        m_joint->setText(tr("Current joint: %1").arg(joint->name));
    for (QPushButton *b : {m_assign, m_remove, m_selectAssigned})
        b->setEnabled(joint != nullptr);
    refreshTable();
}

void WeightsPanel::refreshTable()
{
    const Document *document = m_state->document();
    m_updating = true;
    m_table->setRowCount(0);
    if (!document) {
        m_updating = false;
        return;
    }
    const Mesh &mesh = document->mesh();
    const std::vector<int> selected = DocumentSelection::selectedVertices(mesh);
    const std::span<const SkinInfluences> weights = meshprops::weights(mesh);
    // Per joint of the selection: how many selected vertices it moves and their mean weight.
    std::map<std::uint32_t, std::pair<int, double>> joints;
    int unweighted = 0;
    for (int v : selected) {
        const SkinInfluences w =
            static_cast<size_t>(v) < weights.size() ? weights[v] : SkinInfluences{};
        if (w.isEmpty())
            ++unweighted;
        for (int k = 0; k < w.count(); ++k) {
            auto &entry = joints[w.joints[k].value];
            ++entry.first;
            entry.second += w.weights[k];
        }
    }
    const QLocale locale;
    m_selectionTitle->setText(
        tr("Selected vertices: %1 (%2 unweighted)")
            .arg(locale.toString(int(selected.size())), locale.toString(unweighted)));
    std::vector<std::pair<std::uint32_t, std::pair<int, double>>> rows(joints.begin(),
                                                                       joints.end());
    std::sort(rows.begin(), rows.end(), [](const auto &a, const auto &b) {
        return a.second.second > b.second.second; // by total weight, heaviest first
    });
    if (rows.size() > size_t(kMaxRows))
        rows.resize(kMaxRows);
    m_table->setRowCount(int(rows.size()));
    for (int r = 0; r < int(rows.size()); ++r) {
        const JointId id{rows[r].first};
        const RigJoint *joint = document->rig().joint(id);
        auto *name = new QTableWidgetItem(joint ? joint->name : tr("(missing joint)"));
        name->setData(Qt::UserRole, id.value);
        name->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        auto *count = new QTableWidgetItem(locale.toString(rows[r].second.first));
        count->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        count->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        const double mean = rows[r].second.second / rows[r].second.first;
        // Whole percents: what the weights are stored as.
        auto *weight = new QTableWidgetItem(locale.toString(mean * 100.0, 'f', 0));
        weight->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        weight->setToolTip(rows[r].second.first < int(selected.size())
                               ? tr("Mean weight over the %n vertices this joint moves; typing a "
                                    "weight gives it to every selected vertex",
                                    nullptr, rows[r].second.first)
                               : tr("Typing a weight gives it to every selected vertex"));
        m_table->setItem(r, 0, name);
        m_table->setItem(r, 1, count);
        m_table->setItem(r, 2, weight);
    }
    m_updating = false;
}

void WeightsPanel::onCellChanged(int row, int column)
{
    if (m_updating || column != 2)
        return;
    const QTableWidgetItem *name = m_table->item(row, 0);
    const QTableWidgetItem *weight = m_table->item(row, 2);
    if (!name || !weight)
        return;
    bool ok = false;
    const double percent = QLocale().toDouble(weight->text(), &ok);
    const JointId joint{name->data(Qt::UserRole).toUInt()};
    // The typed weight for every selected vertex on that joint (0 takes them off it).
    if (ok && percent <= 0.0)
        m_weights->removeSelected(joint);
    else if (ok && percent <= 100.0)
        m_weights->assignSelected(percent / 100.0, joint);
    m_refresh->start(); // a refused or unchanged edit shows the stored value again
}

} // namespace marionette
