#include "sketchdrag.h"

#include "model/commands/setreferenceimagecommand.h"
#include "model/documentpreview.h"

namespace marionette {

SketchDrag::SketchDrag() = default;

SketchDrag::~SketchDrag() = default;

bool SketchDrag::begin(Document *document, const ReferenceImage &image, const QPointF &planePoint)
{
    cancel();
    m_preview = std::make_unique<DocumentPreview>(document);
    if (!m_preview->isActive()) {
        m_preview.reset();
        return false;
    }
    m_start = image;
    m_press = planePoint;
    m_offset = {};
    return true;
}

bool SketchDrag::isActive() const
{
    return m_preview && m_preview->isActive();
}

void SketchDrag::moveTo(const QPointF &planePoint)
{
    if (!isActive())
        return;
    m_offset = planePoint - m_press;
    ReferenceImage moved = m_start;
    moved.centre += m_offset;
    m_preview->setReferenceImage(moved);
}

void SketchDrag::finish()
{
    if (!isActive()) {
        m_preview.reset();
        return;
    }
    ReferenceImage moved = m_start;
    moved.centre += m_offset;
    Document *document = m_preview->document();
    m_preview->commit([&] { return std::make_unique<SetReferenceImageCommand>(document, moved); });
    m_preview.reset();
}

void SketchDrag::cancel()
{
    if (m_preview)
        m_preview->revert();
    m_preview.reset();
}

} // namespace marionette
