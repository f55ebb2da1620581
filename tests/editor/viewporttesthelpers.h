#pragma once

// Shared by the viewport GUI tests: a viewport on the sample humanoid, captures, and pixel
// helpers. Header-only so each tst_*.cpp stays one self-contained QTest executable.

#include "editor/application/editorstate.h"
#include "editor/viewport/viewportwidget.h"
#include "model/document.h"
#include "model/hanim/samplehumanoid.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QColor>
#include <QDir>
#include <QImage>
#include <QRect>
#include <QTest>
#include <QWindow>

#include <cmath>
#include <memory>

namespace marionette::testing {

/// A viewport widget (no main window) showing a document with the sample humanoid.
struct ViewportFixture
{
    Document document;
    EditorState state;
    std::unique_ptr<ViewportWidget> widget;

    bool open(QSize size = QSize(1200, 900))
    {
        document.resetContent(makeSampleHumanoid());
        if (document.rig().isEmpty())
            return false;
        state.setDocument(&document);
        widget = std::make_unique<ViewportWidget>(&state);
        widget->resize(size);
        widget->show();
        return QTest::qWaitForWindowExposed(widget->renderWindow(), 10000);
    }

    /// A frame of the current state.
    QImage capture() { return widget->captureFrame(); }

    /// The same frame without mesh and skeleton: what the model covers is what differs.
    QImage captureBackground()
    {
        const bool mesh = widget->isMeshVisible();
        const bool bones = widget->areBonesVisible();
        widget->setMeshVisible(false);
        widget->setBonesVisible(false);
        QImage image = capture();
        widget->setMeshVisible(mesh);
        widget->setBonesVisible(bones);
        return image;
    }

    JointId joint(const char *name) const
    {
        JointId id = document.rig().findByName(QString::fromLatin1(name));
        if (!id.isValid())
            id = document.rig().findByHanimName(QString::fromLatin1(name));
        return id;
    }

    Eigen::Vector3d restPosition(JointId id) const
    {
        const int index = document.rig().indexOf(id);
        return index >= 0 ? document.rig().restWorldPositions()[index] : Eigen::Vector3d::Zero();
    }

    Eigen::Vector3d posedPosition(JointId id) const
    {
        const int index = document.rig().indexOf(id);
        return index >= 0 ? Eigen::Vector3d(
                                document.rig().posedWorldMatrices()[index].topRightCorner<3, 1>())
                          : Eigen::Vector3d::Zero();
    }

    /// Where a model point appears in the render window.
    QPoint pixel(ViewKind view, const Eigen::Vector3d &p) const
    {
        const QPointF f = widget->projectToWindow(view, p);
        return QPoint(int(std::lround(f.x())), int(std::lround(f.y())));
    }

    /// Model units per pixel in an orthographic view (from two projected points).
    double unitsPerPixel(ViewKind view) const
    {
        const QPointF a = widget->projectToWindow(view, Eigen::Vector3d(0, 0, 0));
        const QPointF b = widget->projectToWindow(view, Eigen::Vector3d(0, 1, 0));
        return 1.0 / std::hypot(a.x() - b.x(), a.y() - b.y());
    }
};

/// Largest difference of one channel.
inline int colorDistance(QRgb a, QRgb b)
{
    return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                     std::abs(qBlue(a) - qBlue(b))});
}

/// Pixels of `rect` where `image` differs from `background` by more than `threshold`.
struct Coverage
{
    QRect bounds;
    int count = 0;
};

inline Coverage coverage(const QImage &image, const QImage &background, const QRect &rect,
                         int threshold = 24)
{
    Coverage c;
    int minX = INT_MAX, minY = INT_MAX, maxX = INT_MIN, maxY = INT_MIN;
    for (int y = rect.top(); y <= rect.bottom(); ++y) {
        for (int x = rect.left(); x <= rect.right(); ++x) {
            if (colorDistance(image.pixel(x, y), background.pixel(x, y)) <= threshold)
                continue;
            ++c.count;
            minX = std::min(minX, x);
            maxX = std::max(maxX, x);
            minY = std::min(minY, y);
            maxY = std::max(maxY, y);
        }
    }
    if (c.count > 0)
        c.bounds = QRect(QPoint(minX, minY), QPoint(maxX, maxY));
    return c;
}

/// True when some pixel within `radius` of `centre` satisfies `test`.
template <typename Test>
bool anyPixelNear(const QImage &image, QPoint centre, int radius, Test test)
{
    for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
            const QPoint p = centre + QPoint(dx, dy);
            if (image.rect().contains(p) && test(QColor(image.pixel(p))))
                return true;
        }
    }
    return false;
}

/// Saves `image` under the test's temporary folder when MARIONETTE_SAVE_FRAMES names a folder
/// (to look at what a test saw).
inline void saveFrame(const QImage &image, const QString &name)
{
    const QString folder = qEnvironmentVariable("MARIONETTE_SAVE_FRAMES");
    if (!folder.isEmpty()) {
        QDir().mkpath(folder);
        image.save(folder + QLatin1Char('/') + name + QLatin1String(".png"));
    }
}

} // namespace marionette::testing
