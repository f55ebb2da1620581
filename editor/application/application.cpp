#include "editor/application/application.h"

#include <QApplication>
#include <QIcon>
#include <QMetaType>

#include "model/changeevent.h"
#include "model/jointid.h"

// Q_INIT_RESOURCE must be used outside any namespace.
static void initMarionetteResources()
{
    Q_INIT_RESOURCE(resources);
}

namespace marionette {

void Application::initResources()
{
    initMarionetteResources();
}

void Application::setIdentity()
{
    QCoreApplication::setOrganizationName(QStringLiteral("Marionette"));
    QCoreApplication::setApplicationName(QStringLiteral("marionette"));
    QCoreApplication::setApplicationVersion(QStringLiteral(MARIONETTE_VERSION));
    QGuiApplication::setApplicationDisplayName(QStringLiteral("Marionette"));
    QGuiApplication::setDesktopFileName(QStringLiteral("marionette"));
    QGuiApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/marionette.svg")));
    qRegisterMetaType<marionette::ChangeEvent>();
    qRegisterMetaType<marionette::JointId>();
}

} // namespace marionette
