#pragma once
// Shared by the posing GUI tests (tst_posing, tst_posingtools): the real main window seen through
// the gizmos' own camera helper, drags through points, posed positions, the drawn mesh.

#include "guitesthelpers.h"

#include "editor/application/animationcontroller.h"
#include "editor/application/editorstate.h"
#include "editor/application/mainactions.h"
#include "editor/application/posecontroller.h"
#include "editor/application/posedmesh.h"
#include "editor/application/poseworkspace.h"
#include "editor/panels/dhpanel.h"
#include "editor/panels/doflimitseditor.h"
#include "editor/panels/jointinspector.h"
#include "editor/panels/poseeditor.h"
#include "editor/panels/swingtwisteditor.h"
#include "editor/panels/timelinepanel.h"
#include "editor/tools/limitgizmo.h"
#include "editor/tools/rotategizmo.h"
#include "kinematics/rangeofmotion.h"
#include "kinematics/rotation.h"
#include "model/animationedit.h"
#include "model/commands/setdoflimitscommand.h"
#include "model/commands/setposecommand.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QSlider>
#include <QSpinBox>
#include <QTableWidget>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace marionette::testing {

inline constexpr double kDeg = std::numbers::pi / 180.0;

inline QAction *action(MainWindow &window, const char *name)
{
    return window.findChild<QAction *>(QLatin1String(name));
}

/// Drags with the left button through `points` (render-window pixels).
inline void dragThrough(QWindow *window, const std::vector<QPoint> &points,
                        Qt::KeyboardModifiers modifiers = {}, bool release = true)
{
    QTest::mousePress(window, Qt::LeftButton, modifiers, points.front());
    for (size_t i = 1; i < points.size(); ++i)
        QTest::mouseMove(window, points[i]);
    if (release)
        QTest::mouseRelease(window, Qt::LeftButton, modifiers, points.back());
}

/// The front view as the gizmos see it (the same camera and size the tools hit-test with).
inline GizmoView frontView(MainWindow &window)
{
    GizmoView view;
    view.viewProjection = window.viewport()->viewProjection(ViewKind::Front);
    const QRect r = window.viewport()->viewRect(ViewKind::Front);
    view.size = Eigen::Vector2d(r.width(), r.height());
    return view;
}

/// A view pixel of the front view as a render-window point.
inline QPoint windowPoint(MainWindow &window, const Eigen::Vector2d &pixel)
{
    const QRect r = window.viewport()->viewRect(ViewKind::Front);
    return QPoint(int(std::lround(pixel.x())), int(std::lround(pixel.y()))) + r.topLeft();
}

inline Eigen::Vector3d posedPosition(const Document &document, JointId joint)
{
    return document.rig()
        .posedWorldMatrices()[document.rig().indexOf(joint)]
        .topRightCorner<3, 1>();
}

/// Screen angle (counter-clockwise, radians) of `b` seen from `a` in the front view.
inline double screenAngle(const GizmoView &view, const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
    const Eigen::Vector3d pa = view.project(a), pb = view.project(b);
    return std::atan2(-(pb.y() - pa.y()), pb.x() - pa.x());
}

inline std::vector<float> meshPositions(MainWindow &window)
{
    const std::span<const float> p = window.editorState()->posedMesh()->positions();
    return {p.begin(), p.end()};
}

inline double largestMove(const std::vector<float> &a, const std::vector<float> &b)
{
    double most = 0.0;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i)
        most = std::max(most, double(std::abs(a[i] - b[i])));
    return most;
}

} // namespace marionette::testing
