#pragma once

#include <QByteArray>
#include <QImage>
#include <QPointF>
#include <QString>

#include <cstdint>
#include <optional>

namespace marionette {

/// The orthographic view a reference sketch stands in.
enum class ReferenceView : std::uint8_t { Front, Side, Top };

/// "front", "side", "top" (file and JSON names) and back.
QString referenceViewName(ReferenceView view);
std::optional<ReferenceView> referenceViewFromName(const QString &name);

/// A reference sketch behind the model in one orthographic view. The original encoded bytes are
/// kept (and saved inside the project) so nothing is re-encoded. `centre` is in model units, in
/// the model coordinates of the view's plane: front (x, y), side (z, y), top (x, z).
struct ReferenceImage
{
    std::uint32_t id = 0;
    ReferenceView view = ReferenceView::Front;
    /// File name the user imported (for display; the data is `bytes`).
    QString name;
    QByteArray bytes;
    QPointF centre;
    /// Width in model units; the height follows the image's aspect ratio.
    double width = 1.0;
    double opacity = 0.5;
    bool visible = true;
    bool locked = false;

    /// Decodes `bytes` (PNG, JPEG, BMP, ...); a null image when they are not a readable image.
    QImage decode() const;
    /// Height in model units from the decoded aspect ratio (width if undecodable).
    double heightFor(const QImage &image) const;

    friend bool operator==(const ReferenceImage &, const ReferenceImage &) = default;
};

} // namespace marionette
