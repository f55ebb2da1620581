#pragma once

#include "editor/application/modellingcontroller.h"

#include <QDialog>

#include <array>

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QStackedWidget;

namespace marionette {

/// Makes a primitive by numbers: the kind (sphere, geosphere, box, cylinder, plane), its
/// parameters (sphere slices × stacks, the paper's 12 × 6 by default; geosphere subdivisions;
/// cylinder sides, stacks and caps; plane divisions and the view it faces), its centre and size.
/// The values are checked as they are typed (primitiveProblem, placementProblem): the problem
/// shows under the fields and OK stays disabled until it is fixed.
class PrimitiveDialog : public QDialog
{
    Q_OBJECT

public:
    explicit PrimitiveDialog(const PrimitiveRequest &request, QWidget *parent = nullptr);

    PrimitiveRequest request() const;
    /// What is wrong with the values as they stand (empty when OK is enabled).
    QString problem() const;

private:
    void validate();

    QComboBox *m_kind;
    QStackedWidget *m_pages;
    QSpinBox *m_slices, *m_stacks, *m_subdivisions, *m_sides, *m_cylinderStacks, *m_divisions;
    QCheckBox *m_caps;
    QComboBox *m_facing;
    std::array<QDoubleSpinBox *, 3> m_centre{}, m_size{};
    QLabel *m_problem;
    QDialogButtonBox *m_buttons;
};

} // namespace marionette
