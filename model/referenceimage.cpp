#include "referenceimage.h"

namespace marionette {

QString referenceViewName(ReferenceView view)
{
    switch (view) {
    case ReferenceView::Front:
        return QStringLiteral("front");
    case ReferenceView::Side:
        return QStringLiteral("side");
    case ReferenceView::Top:
        return QStringLiteral("top");
    }
    return QStringLiteral("front");
}

std::optional<ReferenceView> referenceViewFromName(const QString &name)
{
    if (name == QLatin1String("front"))
        return ReferenceView::Front;
    if (name == QLatin1String("side"))
        return ReferenceView::Side;
    if (name == QLatin1String("top"))
        return ReferenceView::Top;
    return std::nullopt;
}

QImage ReferenceImage::decode() const
{
    QImage image;
    image.loadFromData(bytes);
    return image;
}

double ReferenceImage::heightFor(const QImage &image) const
{
    if (image.isNull() || image.width() == 0)
        return width;
    return width * image.height() / image.width();
}

} // namespace marionette
