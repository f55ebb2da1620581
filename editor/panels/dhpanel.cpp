#include "dhpanel.h"

#include "editor/application/editorstate.h"
#include "kinematics/rotation.h"
#include "model/changeevent.h"
#include "model/document.h"

#include <QCheckBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace marionette {

namespace {

QString matrixText(const Eigen::Matrix4d &m)
{
    QStringList rows;
    for (int r = 0; r < 4; ++r) {
        QStringList cells;
        for (int c = 0; c < 4; ++c)
            cells << QString::number(m(r, c), 'f', 4).rightJustified(9);
        rows << cells.join(QLatin1Char(' '));
    }
    return rows.join(QLatin1Char('\n'));
}

} // namespace

// Columns of the table.
enum Column { kJoint, kAxis, kTheta, kD, kA, kAlpha, kQ, kColumns };

DhPanel::DhPanel(EditorState *state, QWidget *parent)
    : QWidget(parent), m_state(state), m_title(new QLabel(this)), m_table(new QTableWidget(this)),
      m_matrices(new QLabel(this)), m_robotMode(new QCheckBox(this)),
      m_addLink(new QPushButton(this)), m_removeLink(new QPushButton(this)),
      m_problem(new QLabel(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    m_title->setWordWrap(true);
    layout->addWidget(m_title);
    auto *robotRow = new QHBoxLayout;
    m_robotMode->setObjectName(QStringLiteral("dhRobotMode"));
    m_addLink->setObjectName(QStringLiteral("dhAddLink"));
    m_removeLink->setObjectName(QStringLiteral("dhRemoveLink"));
    robotRow->addWidget(m_robotMode, 1);
    robotRow->addWidget(m_addLink);
    robotRow->addWidget(m_removeLink);
    layout->addLayout(robotRow);
    m_problem->setObjectName(QStringLiteral("dhProblem"));
    m_problem->setWordWrap(true);
    m_problem->setStyleSheet(QStringLiteral("color: #c62828;"));
    m_problem->hide();
    layout->addWidget(m_problem);
    connect(m_robotMode, &QCheckBox::toggled, this, &DhPanel::setRobotMode);
    connect(m_addLink, &QPushButton::clicked, this, &DhPanel::addRobotLink);
    connect(m_removeLink, &QPushButton::clicked, this, &DhPanel::removeRobotLink);
    connect(m_table, &QTableWidget::cellChanged, this, &DhPanel::cellEdited);
    m_table->setObjectName(QStringLiteral("dhTable"));
    m_table->setColumnCount(kColumns);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->setVisible(false);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    layout->addWidget(m_table, 1);
    m_matrices->setObjectName(QStringLiteral("dhMatrices"));
    m_matrices->setFont(QFont(QStringLiteral("monospace")));
    m_matrices->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_matrices);
    connect(state, &EditorState::documentChanged, this, [this](Document *document) {
        if (m_document)
            disconnect(m_document, nullptr, this, nullptr);
        m_document = document;
        if (document)
            connect(document, &Document::changed, this, &DhPanel::documentChanged);
        clear();
    });
    if (Document *document = state->document()) {
        m_document = document;
        connect(document, &Document::changed, this, &DhPanel::documentChanged);
    }
    retranslateUi();
}

bool DhPanel::showSelectedChain(QString *error)
{
    const std::vector<JointId> selected = m_state->selectedJoints();
    const Rig &rig = m_state->document()->rig();
    if (selected.empty()) {
        *error = tr("Select the chain's end joint (and its first joint) first.");
        return false;
    }
    JointId root = selected.front();
    JointId end = selected.back();
    if (selected.size() == 1) {
        while (const RigJoint *joint = rig.joint(root)) {
            if (!joint->parent.isValid())
                break;
            root = joint->parent;
        }
    } else if (rig.isAncestorOrSelf(end, root)) {
        std::swap(root, end);
    }
    return showChain(root, end, error);
}

bool DhPanel::showChain(JointId root, JointId end, QString *error)
{
    std::optional<DhChain> chain = DhChain::build(m_state->document()->rig(), root, end, error);
    if (!chain)
        return false;
    m_chain = std::move(chain);
    refresh();
    return true;
}

void DhPanel::clear()
{
    m_chain.reset();
    m_robot = false;
    m_robotMode->setChecked(false);
    m_state->setDhFrames({});
    refresh();
}

void DhPanel::documentChanged(const ChangeEvent &event)
{
    if (!m_chain || (m_robot && !event.isEverything()))
        return; // a robot chain is the table's, not the joints'
    if (event.isEverything()) {
        clear();
        return;
    }
    if (!event.touchesAny(ChangeEvent::kJointParts))
        return;
    if (rebuildFromJoints())
        refresh();
}

bool DhPanel::rebuildFromJoints()
{
    QString error;
    std::optional<DhChain> chain =
        DhChain::build(m_state->document()->rig(), m_chain->root, m_chain->end, &error);
    if (!chain) {
        clear();
        return false;
    }
    m_chain = std::move(chain);
    return true;
}

void DhPanel::refresh()
{
    m_filling = true;
    m_robotMode->setEnabled(m_chain.has_value());
    m_addLink->setVisible(m_robot);
    m_removeLink->setVisible(m_robot);
    m_removeLink->setEnabled(m_robot && m_chain && m_chain->table.links.size() > 1);
    m_table->setEditTriggers(m_robot ? QAbstractItemView::DoubleClicked |
                                           QAbstractItemView::EditKeyPressed |
                                           QAbstractItemView::AnyKeyPressed
                                     : QAbstractItemView::NoEditTriggers);
    if (!m_chain) {
        m_title->setText(tr("No chain: select a chain's joints and use Pose ▸ DH Chain from "
                            "Selection."));
        m_table->setRowCount(0);
        m_matrices->clear();
        m_filling = false;
        return;
    }
    const Rig &rig = m_state->document()->rig();
    const RigJoint *root = rig.joint(m_chain->root);
    const RigJoint *end = rig.joint(m_chain->end);
    m_title->setText(tr("Chain %1 → %2: %n links", nullptr, int(m_chain->table.links.size()))
                         .arg(root ? root->name : QString(), end ? end->name : QString()));
    static const char *const axes[] = {"x", "y", "z"};
    m_table->setRowCount(int(m_chain->table.links.size()));
    for (int i = 0; i < int(m_chain->table.links.size()); ++i) {
        const DhLink &link = m_chain->table.links[i];
        const DhLinkSource &source = m_chain->table.sources[i];
        // A link added to a robot chain carries its own label; a derived fixed link has none.
        const QString joint = !m_chain->jointNames[i].isEmpty() ? m_chain->jointNames[i]
                              : source.isFixed()                ? tr("fixed")
                                                                : QString();
        const QString values[7] = {joint,
                                   source.isFixed() ? QString() : QLatin1String(axes[source.axis]),
                                   QString::number(radiansToDegrees(link.theta), 'f', 2),
                                   QString::number(link.d, 'f', 4),
                                   QString::number(link.a, 'f', 4),
                                   QString::number(radiansToDegrees(link.alpha), 'f', 2),
                                   QString::number(radiansToDegrees(m_chain->q[i]), 'f', 2)};
        for (int c = 0; c < kColumns; ++c) {
            auto *item = new QTableWidgetItem(values[c]);
            if (c == kJoint || c == kAxis || !m_robot)
                item->setFlags(item->flags() & ~Qt::ItemIsEditable);
            m_table->setItem(i, c, item);
        }
    }
    m_filling = false;
    if (m_robot) {
        m_matrices->setText(tr("T = A1…An of the edited chain (from the frame of %1's parent; "
                               "the skeleton is unchanged):\n%2")
                                .arg(root ? root->name : QString(), matrixText(m_chain->t)));
    } else {
        const double difference = (m_chain->t - m_chain->fk).cwiseAbs().maxCoeff();
        m_matrices->setText(tr("T = A1…An:\n%1\nFK of %2 in the frame of %3's parent (largest "
                               "difference %4):\n%5")
                                .arg(matrixText(m_chain->t), end ? end->name : QString(),
                                     root ? root->name : QString(),
                                     QString::number(difference, 'g', 2), matrixText(m_chain->fk)));
    }
    m_state->setDhFrames(m_chain->frames);
}

void DhPanel::setRobotMode(bool on)
{
    if (on == m_robot)
        return;
    m_problem->hide();
    if (!m_chain) {
        m_robotMode->setChecked(false);
        return;
    }
    m_robot = on;
    m_robotMode->setChecked(on);
    // Back to the table the joints give.
    if (!on && !rebuildFromJoints())
        return;
    refresh();
}

void DhPanel::addRobotLink()
{
    if (!m_robot || !m_chain)
        return;
    m_chain->table.links.push_back(DhLink{});
    m_chain->table.sources.push_back(DhLinkSource{});
    m_chain->q.push_back(0.0);
    m_chain->jointNames.push_back(tr("link %1").arg(m_chain->table.links.size()));
    recomputeRobotChain();
    refresh();
}

void DhPanel::removeRobotLink()
{
    if (!m_robot || !m_chain || m_chain->table.links.size() <= 1)
        return;
    m_chain->table.links.pop_back();
    m_chain->table.sources.pop_back();
    m_chain->q.pop_back();
    m_chain->jointNames.pop_back();
    recomputeRobotChain();
    refresh();
}

void DhPanel::cellEdited(int row, int column)
{
    if (m_filling || !m_robot || !m_chain || row < 0 || row >= int(m_chain->table.links.size()))
        return;
    QTableWidgetItem *item = m_table->item(row, column);
    if (!item)
        return;
    bool ok = false;
    QString text = item->text().trimmed();
    double value = QLocale().toDouble(text, &ok);
    if (!ok)
        value = QLocale::c().toDouble(text, &ok);
    if (!ok || !std::isfinite(value) || std::abs(value) > 1e6) {
        m_problem->setText(
            tr("“%1” is not a number: link %2 keeps its value.").arg(text.left(40)).arg(row + 1));
        m_problem->show();
        refresh();
        return;
    }
    m_problem->hide();
    DhLink &link = m_chain->table.links[row];
    switch (column) {
    case kTheta:
        link.theta = degreesToRadians(value);
        break;
    case kD:
        link.d = value;
        break;
    case kA:
        link.a = value;
        break;
    case kAlpha:
        link.alpha = degreesToRadians(value);
        break;
    case kQ:
        m_chain->q[row] = degreesToRadians(value);
        break;
    default:
        return;
    }
    recomputeRobotChain();
    refresh();
}

void DhPanel::recomputeRobotChain()
{
    // Revolute links (the derived table's kind): q adds to θ. The base frame stays where the
    // root's parent is.
    const Eigen::Matrix4d base =
        m_chain->frames.empty() ? Eigen::Matrix4d::Identity() : m_chain->frames.front();
    std::vector<Eigen::Matrix4d> frames{base};
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    for (size_t i = 0; i < m_chain->table.links.size(); ++i) {
        t = t * m_chain->table.links[i].matrix(i < m_chain->q.size() ? m_chain->q[i] : 0.0);
        frames.push_back(base * t);
    }
    m_chain->t = t;
    m_chain->frames = std::move(frames);
}

void DhPanel::retranslateUi()
{
    m_robotMode->setText(tr("Edit as a robot chain"));
    m_robotMode->setToolTip(tr("Edit θ, d, a, α and q yourself, add and remove links: T and the "
                               "frames follow the table; the skeleton is not changed"));
    m_addLink->setText(tr("Add Link"));
    m_removeLink->setText(tr("Remove Link"));
    m_table->setHorizontalHeaderLabels(
        {tr("Joint"), tr("Axis"), tr("θ (°)"), tr("d"), tr("a"), tr("α (°)"), tr("q (°)")});
    refresh();
}

void DhPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

} // namespace marionette
