#pragma once
// Shared by the editor GUI tests: a private settings/data folder, generated test files, and a
// recorder that answers the main window's dialogs so nothing modal blocks a test.

#include "editor/application/application.h"
#include "editor/application/mainwindow.h"
#include "editor/application/userprompts.h"
#include "editor/viewport/viewportwidget.h"
#include "model/document.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QDialog>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QPainter>
#include <QPointer>
#include <QQueue>
#include <QScreen>
#include <QStandardPaths>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QTextStream>
#include <QTimer>
#include <QVector3D>
#include <QtTest>

#include <functional>
#include <memory>
#include <optional>

namespace marionette::testing {

/// Points QSettings and QStandardPaths at a fresh private folder (before anything reads them)
/// so tests never see or change the user's settings, recent files or recovery files.
/// The joint with H-Anim name `name`, else the joint named `name` (invalid if none).
inline JointId jointByHanim(const Document &document, const char *name)
{
    const QString n = QString::fromLatin1(name);
    const JointId id = document.rig().findByHanimName(n);
    return id.isValid() ? id : document.rig().findByName(n);
}

inline QString isolateUserFolders()
{
    static QTemporaryDir dir;
    qputenv("XDG_CONFIG_HOME", QFile::encodeName(dir.filePath(QStringLiteral("config"))));
    qputenv("XDG_DATA_HOME", QFile::encodeName(dir.filePath(QStringLiteral("data"))));
    qputenv("XDG_CACHE_HOME", QFile::encodeName(dir.filePath(QStringLiteral("cache"))));
    Application::initResources();
    Application::setIdentity();
    return dir.path();
}

/// A box `size` big with its minimum corner at `origin`, as an OBJ file (12 triangles).
inline bool writeBoxObj(const QString &path, const QVector3D &origin, const QVector3D &size)
{
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
        return false;
    QTextStream out(&file);
    for (int i = 0; i < 8; ++i) {
        const float x = origin.x() + ((i & 1) ? size.x() : 0.0f);
        const float y = origin.y() + ((i & 2) ? size.y() : 0.0f);
        const float z = origin.z() + ((i & 4) ? size.z() : 0.0f);
        out << "v " << x << ' ' << y << ' ' << z << '\n';
    }
    // Outward-wound quads of the cube, split in two triangles each (1-based indices).
    const int quads[6][4] = {{1, 3, 4, 2}, {5, 6, 8, 7}, {1, 2, 6, 5},
                             {3, 7, 8, 4}, {1, 5, 7, 3}, {2, 4, 8, 6}};
    for (const auto &q : quads) {
        out << "f " << q[0] << ' ' << q[1] << ' ' << q[2] << '\n';
        out << "f " << q[0] << ' ' << q[2] << ' ' << q[3] << '\n';
    }
    return true;
}

/// A crude standing figure made of boxes (legs, feet pointing +Z, torso, arms hanging, head),
/// `height` tall, its feet's centre at `origin`: enough body for "Place at origin" to find.
inline bool writeFigureObj(const QString &path, const QVector3D &origin, float height)
{
    struct Box
    {
        QVector3D min, max;
    };
    const float s = height / 1.7f;
    const Box boxes[] = {
        {{-0.16f, 0.06f, -0.07f}, {-0.04f, 0.85f, 0.07f}}, // right leg
        {{0.04f, 0.06f, -0.07f}, {0.16f, 0.85f, 0.07f}},   // left leg
        {{-0.16f, 0.0f, -0.07f}, {-0.04f, 0.06f, 0.18f}},  // right foot
        {{0.04f, 0.0f, -0.07f}, {0.16f, 0.06f, 0.18f}},    // left foot
        {{-0.18f, 0.85f, -0.1f}, {0.18f, 1.45f, 0.1f}},    // torso
        {{-0.28f, 0.8f, -0.05f}, {-0.19f, 1.42f, 0.05f}},  // right arm
        {{0.19f, 0.8f, -0.05f}, {0.28f, 1.42f, 0.05f}},    // left arm
        {{-0.1f, 1.46f, -0.1f}, {0.1f, 1.7f, 0.1f}},       // head
    };
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
        return false;
    QTextStream out(&file);
    const int quads[6][4] = {{1, 3, 4, 2}, {5, 6, 8, 7}, {1, 2, 6, 5},
                             {3, 7, 8, 4}, {1, 5, 7, 3}, {2, 4, 8, 6}};
    int base = 0;
    for (const Box &box : boxes) {
        for (int i = 0; i < 8; ++i) {
            const float x = (i & 1) ? box.max.x() : box.min.x();
            const float y = (i & 2) ? box.max.y() : box.min.y();
            const float z = (i & 4) ? box.max.z() : box.min.z();
            out << "v " << origin.x() + s * x << ' ' << origin.y() + s * y << ' '
                << origin.z() + s * z << '\n';
        }
        for (const auto &q : quads) {
            out << "f " << base + q[0] << ' ' << base + q[1] << ' ' << base + q[2] << '\n';
            out << "f " << base + q[0] << ' ' << base + q[2] << ' ' << base + q[3] << '\n';
        }
        base += 8;
    }
    return true;
}

/// A sketch-like PNG: a light background with a dark figure outline, `w` × `h` pixels.
inline bool writeSketchPng(const QString &path, int w, int h, const char *format = "PNG")
{
    QImage image(w, h, QImage::Format_RGB32);
    image.fill(QColor(245, 240, 230));
    QPainter p(&image);
    p.setPen(QPen(QColor(40, 40, 60), 3));
    p.drawEllipse(QPointF(w / 2.0, h * 0.1), w * 0.08, h * 0.06);
    p.drawLine(QPointF(w / 2.0, h * 0.16), QPointF(w / 2.0, h * 0.55));
    p.drawLine(QPointF(w / 2.0, h * 0.55), QPointF(w * 0.4, h * 0.95));
    p.drawLine(QPointF(w / 2.0, h * 0.55), QPointF(w * 0.6, h * 0.95));
    p.end();
    return image.save(path, format);
}

/// Answers the next modal dialog with `answer` (which may check it with QVERIFY/QCOMPARE and
/// should close it): call it right before what opens the dialog. The dialog is closed whatever
/// happens in `answer`, even when a check in it fails (QVERIFY returns from `answer`, not from
/// the test), and after `timeoutMs` at the latest, so a modal exec() can never hang the test;
/// a failed check still fails the test. Returns nothing: use variables the lambda sets.
inline void answerNextDialog(QObject *context, std::function<void(QDialog *)> answer,
                             int timeoutMs = 20000)
{
    auto attempt = std::make_shared<std::function<void(int)>>();
    *attempt = [context, answer, timeoutMs, attempt](int waited) {
        QPointer<QDialog> dialog = qobject_cast<QDialog *>(QApplication::activeModalWidget());
        if (!dialog) {
            if (waited >= timeoutMs) {
                QTest::qFail("no modal dialog appeared", __FILE__, __LINE__);
                return;
            }
            QTimer::singleShot(10, context, [attempt, waited] { (*attempt)(waited + 10); });
            return;
        }
        // Whatever answer() does or fails to do, the dialog goes: first right after it, and a
        // dialog answer() left open on purpose (to be closed by a later event) by the timeout.
        QTimer::singleShot(timeoutMs, dialog, [dialog] {
            if (dialog && dialog->isVisible()) {
                QTest::qFail("the dialog was still open", __FILE__, __LINE__);
                dialog->reject();
            }
        });
        answer(dialog);
        if (dialog && dialog->isVisible() && QTest::currentTestFailed())
            dialog->reject();
    };
    QTimer::singleShot(0, context, [attempt] { (*attempt)(0); });
}

/// Answers the window's dialogs: messages are recorded, questions and file dialogs take the
/// next queued answer (an unexpected one fails the test and cancels).
class PromptRecorder
{
public:
    struct Message
    {
        UserPrompts::Severity severity;
        QString title;
        QString text;
    };

    /// Queue this to answer a question with Cancel (Escape).
    static inline const QString kCancel = QStringLiteral("<cancel>");

    explicit PromptRecorder(UserPrompts *prompts)
    {
        prompts->setMessageHandler(
            [this](UserPrompts::Severity s, const QString &title, const QString &text) {
                messages.append({s, title, text});
            });
        prompts->setQuestionHandler(
            [this](const QString &title, const QString &text, const QStringList &choices) {
                questions << text;
                if (answers.isEmpty()) {
                    unexpected << QStringLiteral("question: %1 %2").arg(title, text);
                    return -1;
                }
                const QString wanted = answers.dequeue();
                if (wanted == kCancel)
                    return -1;
                const int index = static_cast<int>(choices.indexOf(wanted));
                if (index < 0)
                    unexpected << QStringLiteral("no choice '%1' in %2")
                                      .arg(wanted, choices.join(QLatin1Char('|')));
                return index;
            });
        prompts->setColorHandler([this](const QString &title, const QColor &) {
            colorRequests << title;
            if (colors.isEmpty()) {
                unexpected << QStringLiteral("colour dialog: %1").arg(title);
                return QColor();
            }
            return colors.dequeue();
        });
        prompts->setFileHandler([this](const UserPrompts::FileRequest &request) {
            fileRequests << request.caption;
            if (files.isEmpty()) {
                unexpected << QStringLiteral("file dialog: %1").arg(request.caption);
                return QString();
            }
            return files.dequeue();
        });
    }

    /// Messages of `severity` (all when unset).
    QStringList texts(std::optional<UserPrompts::Severity> severity = std::nullopt) const
    {
        QStringList list;
        for (const Message &m : messages) {
            if (!severity || m.severity == *severity)
                list << m.text;
        }
        return list;
    }
    bool hasErrors() const { return !texts(UserPrompts::Severity::Error).isEmpty(); }

    QList<Message> messages;
    QStringList questions;
    QStringList fileRequests;
    QQueue<QString> answers;
    QQueue<QString> files;
    QStringList colorRequests;
    QQueue<QColor> colors;
    QStringList unexpected;
};

/// Types `text` into a spin box as a user does (select all, type, Enter).
inline void typeInto(QAbstractSpinBox *box, const QString &text)
{
    box->setFocus();
    QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Return);
}

/// The menu of the window's menu bar with this object name ("menuFile", ...).
inline QMenu *menu(MainWindow &window, const char *name)
{
    return window.menuBar()->findChild<QMenu *>(QLatin1String(name));
}

/// Saves a picture of the whole window (3D area included) when MARIONETTE_SCREENSHOT_DIR is
/// set, for a person to look at the layout. QWidget::grab() would show the 3D area grey, so the
/// screen is grabbed.
inline void keepScreenshot(MainWindow &window, const QString &name)
{
    const QString dir = qEnvironmentVariable("MARIONETTE_SCREENSHOT_DIR");
    // Two frames: the views may just have been resized (a panel grew), and the frame after a
    // resize can come before the scene is drawn again.
    window.viewport()->captureFrame();
    QVERIFY(!window.viewport()->captureFrame().isNull());
    QCoreApplication::processEvents();
    const QImage image = window.screen()->grabWindow(window.winId()).toImage();
    QVERIFY(!image.isNull());
    if (!dir.isEmpty())
        image.save(QDir(dir).filePath(name));
}

/// Opens the real main window on the sample humanoid as the tool tests use it: 1500 × 950, the
/// front view maximised and framed, one frame rendered; `prompts` records its dialogs. Call from
/// a test's init().
inline void openFrontViewWindow(std::unique_ptr<MainWindow> &window,
                                std::unique_ptr<PromptRecorder> &prompts)
{
    window = std::make_unique<MainWindow>();
    prompts = std::make_unique<PromptRecorder>(window->prompts());
    window->resize(1500, 950);
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    window->viewport()->maximiseView(ViewKind::Front);
    window->viewport()->frameAll();
    QVERIFY(!window->viewport()->captureFrame().isNull());
}

/// The counterpart of openFrontViewWindow() for a test's cleanup(): no dialog may have come
/// that the test did not expect; then the window goes.
inline void closeCheckedWindow(std::unique_ptr<MainWindow> &window,
                               std::unique_ptr<PromptRecorder> &prompts)
{
    const QStringList unexpected = prompts ? prompts->unexpected : QStringList();
    prompts.reset();
    window.reset();
    QVERIFY2(unexpected.isEmpty(), qPrintable(unexpected.join('\n')));
}

} // namespace marionette::testing
