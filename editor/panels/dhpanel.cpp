#include "dhpanel.h"

#include "editor/application/editorstate.h"
#include "kinematics/rotation.h"
#include "model/changeevent.h"
#include "model/document.h"

#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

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

DhPanel::DhPanel(EditorState *state, QWidget *parent)
    : QWidget(parent), m_state(state), m_title(new QLabel(this)), m_table(new QTableWidget(this)),
      m_matrices(new QLabel(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    m_title->setWordWrap(true);
    layout->addWidget(m_title);
    m_table->setObjectName(QStringLiteral("dhTable"));
    m_table->setColumnCount(7);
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
    m_state->setDhFrames({});
    refresh();
}

void DhPanel::documentChanged(const ChangeEvent &event)
{
    if (!m_chain)
        return;
    if (event.isEverything()) {
        clear();
        return;
    }
    if (!event.touchesAny(ChangeEvent::kJointParts))
        return;
    QString error;
    std::optional<DhChain> chain =
        DhChain::build(m_state->document()->rig(), m_chain->root, m_chain->end, &error);
    if (!chain) {
        clear();
        return;
    }
    m_chain = std::move(chain);
    refresh();
}

void DhPanel::refresh()
{
    if (!m_chain) {
        m_title->setText(tr("No chain: select a chain's joints and use Pose ▸ DH Chain from "
                            "Selection."));
        m_table->setRowCount(0);
        m_matrices->clear();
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
        const QString joint = source.isFixed() ? tr("fixed") : m_chain->jointNames[i];
        const QString values[7] = {joint,
                                   source.isFixed() ? QString() : QLatin1String(axes[source.axis]),
                                   QString::number(radiansToDegrees(link.theta), 'f', 2),
                                   QString::number(link.d, 'f', 4),
                                   QString::number(link.a, 'f', 4),
                                   QString::number(radiansToDegrees(link.alpha), 'f', 2),
                                   QString::number(radiansToDegrees(m_chain->q[i]), 'f', 2)};
        for (int c = 0; c < 7; ++c)
            m_table->setItem(i, c, new QTableWidgetItem(values[c]));
    }
    const double difference = (m_chain->t - m_chain->fk).cwiseAbs().maxCoeff();
    m_matrices->setText(tr("T = A1…An:\n%1\nFK of %2 in the frame of %3's parent (largest "
                           "difference %4):\n%5")
                            .arg(matrixText(m_chain->t), end ? end->name : QString(),
                                 root ? root->name : QString(), QString::number(difference, 'g', 2),
                                 matrixText(m_chain->fk)));
    m_state->setDhFrames(m_chain->frames);
}

void DhPanel::retranslateUi()
{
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
