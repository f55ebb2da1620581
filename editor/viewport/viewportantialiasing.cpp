#include "viewportantialiasing.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>

namespace marionette {

namespace {

Antialiasing g_mode = Antialiasing::Automatic;

constexpr int kSamples = 4;

} // namespace

void setViewportAntialiasing(Antialiasing mode)
{
    g_mode = mode;
}

Antialiasing viewportAntialiasing()
{
    return g_mode;
}

int viewportSampleCount()
{
    switch (g_mode) {
    case Antialiasing::On:
        return kSamples;
    case Antialiasing::Off:
        return 0;
    case Antialiasing::Automatic:
        break;
    }
    return isSoftwareRenderer(openGlRendererName()) ? 0 : kSamples;
}

QString openGlRendererName()
{
    // Asked once: making a context costs a few milliseconds, and the answer cannot change.
    static const QString name = [] {
        QOpenGLContext context;
        if (!context.create())
            return QString();
        QOffscreenSurface surface;
        surface.setFormat(context.format());
        surface.create();
        if (!surface.isValid() || !context.makeCurrent(&surface))
            return QString();
        const auto *text =
            reinterpret_cast<const char *>(context.functions()->glGetString(GL_RENDERER));
        QString result = text ? QString::fromLatin1(text) : QString();
        context.doneCurrent();
        return result;
    }();
    return name;
}

bool isSoftwareRenderer(const QString &rendererName)
{
    // Mesa's CPU drivers and Microsoft's: what LIBGL_ALWAYS_SOFTWARE, virtual machines and
    // remote sessions give.
    for (const char *software : {"llvmpipe", "softpipe", "swrast", "Software Rasterizer", "SWR",
                                 "GDI Generic", "Microsoft Basic Render"}) {
        if (rendererName.contains(QLatin1String(software), Qt::CaseInsensitive))
            return true;
    }
    return false;
}

} // namespace marionette
