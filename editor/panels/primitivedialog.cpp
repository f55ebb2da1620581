#include "primitivedialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace marionette {

namespace {

// Wider than the model's ranges on purpose: a value out of range is typed, shown with the
// model's own message, and OK waits (instead of the spin box silently clamping it).
QSpinBox *intBox(QWidget *parent, const char *name, int value)
{
    auto *box = new QSpinBox(parent);
    box->setObjectName(QLatin1String(name));
    box->setRange(-1000, 100000);
    box->setValue(value);
    return box;
}

} // namespace

PrimitiveDialog::PrimitiveDialog(const PrimitiveRequest &request, QWidget *parent) : QDialog(parent)
{
    setObjectName(QStringLiteral("primitiveDialog"));
    setWindowTitle(tr("Add Primitive"));
    auto *layout = new QVBoxLayout(this);
    auto *top = new QFormLayout;
    m_kind = new QComboBox(this);
    m_kind->setObjectName(QStringLiteral("kind"));
    m_kind->addItems({tr("Sphere"), tr("GeoSphere"), tr("Box"), tr("Cylinder"), tr("Plane")});
    top->addRow(tr("Primitive"), m_kind);
    layout->addLayout(top);

    m_pages = new QStackedWidget(this);
    auto page = [this](QFormLayout **form) {
        auto *w = new QWidget(m_pages);
        *form = new QFormLayout(w);
        (*form)->setContentsMargins(0, 0, 0, 0);
        m_pages->addWidget(w);
    };
    QFormLayout *form = nullptr;
    page(&form);
    m_slices = intBox(this, "slices", request.sphere.slices);
    m_stacks = intBox(this, "stacks", request.sphere.stacks);
    form->addRow(tr("Slices (around)"), m_slices);
    form->addRow(tr("Stacks (pole to pole)"), m_stacks);
    page(&form);
    m_subdivisions = intBox(this, "subdivisions", request.geoSphere.subdivisions);
    form->addRow(tr("Subdivisions"), m_subdivisions);
    page(&form);
    form->addRow(new QLabel(tr("8 vertices, 12 triangles, flat sides."), this));
    page(&form);
    m_sides = intBox(this, "sides", request.cylinder.sides);
    m_cylinderStacks = intBox(this, "cylinderStacks", request.cylinder.stacks);
    m_caps = new QCheckBox(tr("Caps"), this);
    m_caps->setObjectName(QStringLiteral("caps"));
    m_caps->setChecked(request.cylinder.caps);
    form->addRow(tr("Sides"), m_sides);
    form->addRow(tr("Stacks"), m_cylinderStacks);
    form->addRow(m_caps);
    page(&form);
    m_divisions = intBox(this, "divisions", request.plane.divisions);
    m_facing = new QComboBox(this);
    m_facing->setObjectName(QStringLiteral("facing"));
    m_facing->addItems({tr("Front"), tr("Side"), tr("Top")});
    m_facing->setCurrentIndex(int(request.plane.facing));
    form->addRow(tr("Divisions"), m_divisions);
    form->addRow(tr("Facing"), m_facing);
    layout->addWidget(m_pages);

    auto *placement = new QFormLayout;
    auto triple = [this, placement](std::array<QDoubleSpinBox *, 3> &boxes, const char *name,
                                    const Eigen::Vector3d &value, const QString &label) {
        auto *row = new QHBoxLayout;
        const char *axes[] = {"X", "Y", "Z"};
        for (int k = 0; k < 3; ++k) {
            boxes[k] = new QDoubleSpinBox(this);
            boxes[k]->setObjectName(QLatin1String(name) + QLatin1String(axes[k]));
            boxes[k]->setDecimals(4);
            boxes[k]->setRange(-1e6, 1e6);
            boxes[k]->setValue(value[k]);
            row->addWidget(boxes[k]);
        }
        placement->addRow(label, row);
    };
    triple(m_centre, "centre", request.placement.centre, tr("Centre"));
    triple(m_size, "size", request.placement.size, tr("Size"));
    layout->addLayout(placement);

    m_problem = new QLabel(this);
    m_problem->setObjectName(QStringLiteral("problem"));
    m_problem->setWordWrap(true);
    m_problem->setStyleSheet(QStringLiteral("color: #d05040"));
    layout->addWidget(m_problem);
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    layout->addWidget(m_buttons);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    m_kind->setCurrentIndex(int(request.kind));
    m_pages->setCurrentIndex(int(request.kind));
    connect(m_kind, &QComboBox::currentIndexChanged, m_pages, &QStackedWidget::setCurrentIndex);
    connect(m_kind, &QComboBox::currentIndexChanged, this, &PrimitiveDialog::validate);
    for (QSpinBox *box :
         {m_slices, m_stacks, m_subdivisions, m_sides, m_cylinderStacks, m_divisions})
        connect(box, &QSpinBox::valueChanged, this, &PrimitiveDialog::validate);
    connect(m_caps, &QCheckBox::toggled, this, &PrimitiveDialog::validate);
    connect(m_facing, &QComboBox::currentIndexChanged, this, &PrimitiveDialog::validate);
    for (auto *boxes : {&m_centre, &m_size}) {
        for (QDoubleSpinBox *box : *boxes)
            connect(box, &QDoubleSpinBox::valueChanged, this, &PrimitiveDialog::validate);
    }
    validate();
}

PrimitiveRequest PrimitiveDialog::request() const
{
    PrimitiveRequest r;
    r.kind = PrimitiveRequest::Kind(m_kind->currentIndex());
    r.sphere = {m_slices->value(), m_stacks->value()};
    r.geoSphere.subdivisions = m_subdivisions->value();
    r.cylinder = {m_sides->value(), m_cylinderStacks->value(), m_caps->isChecked()};
    r.plane.divisions = m_divisions->value();
    r.plane.facing = ReferenceView(m_facing->currentIndex());
    for (int k = 0; k < 3; ++k) {
        r.placement.centre[k] = m_centre[k]->value();
        r.placement.size[k] = m_size[k]->value();
    }
    return r;
}

QString PrimitiveDialog::problem() const
{
    return primitiveRequestProblem(request());
}

void PrimitiveDialog::validate()
{
    const QString text = problem();
    m_problem->setText(text);
    m_problem->setVisible(!text.isEmpty());
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(text.isEmpty());
}

} // namespace marionette
