#include "referenceimagespanel.h"

#include "model/commands/removereferenceimagecommand.h"
#include "model/commands/setreferenceimagecommand.h"
#include "model/document.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPixmap>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

namespace marionette {

namespace {

QDoubleSpinBox *makeBox(QWidget *parent, const QString &name, double min, double max)
{
    auto *box = new QDoubleSpinBox(parent);
    box->setObjectName(name);
    box->setRange(min, max);
    box->setDecimals(3);
    box->setSingleStep(0.05);
    box->setKeyboardTracking(false);
    box->setAccelerated(true);
    return box;
}

} // namespace

ReferenceImagesPanel::ReferenceImagesPanel(Document *document, QWidget *parent)
    : QWidget(parent), m_document(document)
{
    setObjectName(QStringLiteral("referenceImagesPanel"));
    m_list = new QListWidget(this);
    m_list->setObjectName(QStringLiteral("referenceList"));
    m_list->setIconSize(QSize(40, 40));
    m_list->setMinimumHeight(90);
    m_add = new QPushButton(QIcon(QStringLiteral(":/icons/import-image.svg")), QString(), this);
    m_add->setObjectName(QStringLiteral("referenceAdd"));
    m_remove = new QPushButton(QIcon(QStringLiteral(":/icons/edit-delete.svg")), QString(), this);
    m_remove->setObjectName(QStringLiteral("referenceRemove"));

    m_details = new QWidget(this);
    auto *form = new QFormLayout(m_details);
    form->setContentsMargins(0, 0, 0, 0);
    m_view = new QComboBox(m_details);
    m_view->setObjectName(QStringLiteral("referenceView"));
    m_view->addItems({QString(), QString(), QString()});
    m_centreX = makeBox(m_details, QStringLiteral("referenceCentreX"), -1e5, 1e5);
    m_centreY = makeBox(m_details, QStringLiteral("referenceCentreY"), -1e5, 1e5);
    m_width = makeBox(m_details, QStringLiteral("referenceWidth"), 0.001, 1e5);
    auto *centre = new QWidget(m_details);
    auto *centreLayout = new QHBoxLayout(centre);
    centreLayout->setContentsMargins(0, 0, 0, 0);
    centreLayout->addWidget(m_centreX, 1);
    centreLayout->addWidget(m_centreY, 1);
    m_opacity = new QSlider(Qt::Horizontal, m_details);
    m_opacity->setObjectName(QStringLiteral("referenceOpacity"));
    m_opacity->setRange(0, 100);
    m_opacityValue = new QLabel(m_details);
    m_opacityValue->setMinimumWidth(
        m_opacityValue->fontMetrics().horizontalAdvance(QStringLiteral("100 %")));
    auto *opacity = new QWidget(m_details);
    auto *opacityLayout = new QHBoxLayout(opacity);
    opacityLayout->setContentsMargins(0, 0, 0, 0);
    opacityLayout->addWidget(m_opacity, 1);
    opacityLayout->addWidget(m_opacityValue);
    m_visible = new QCheckBox(m_details);
    m_visible->setObjectName(QStringLiteral("referenceVisible"));
    m_visible->setIcon(QIcon(QStringLiteral(":/icons/object-visible.svg")));
    m_locked = new QCheckBox(m_details);
    m_locked->setObjectName(QStringLiteral("referenceLocked"));
    m_locked->setIcon(QIcon(QStringLiteral(":/icons/object-locked.svg")));
    auto *flags = new QWidget(m_details);
    auto *flagsLayout = new QHBoxLayout(flags);
    flagsLayout->setContentsMargins(0, 0, 0, 0);
    flagsLayout->addWidget(m_visible);
    flagsLayout->addWidget(m_locked);
    flagsLayout->addStretch(1);
    m_viewLabel = new QLabel(m_details);
    m_centreLabel = new QLabel(m_details);
    m_widthLabel = new QLabel(m_details);
    m_opacityLabel = new QLabel(m_details);
    form->addRow(m_viewLabel, m_view);
    form->addRow(m_centreLabel, centre);
    form->addRow(m_widthLabel, m_width);
    form->addRow(m_opacityLabel, opacity);
    form->addRow(flags);
    m_problem = new QLabel(m_details);
    m_problem->setWordWrap(true);
    m_problem->setStyleSheet(QStringLiteral("color: #c62828;"));
    m_problem->hide();
    form->addRow(m_problem);

    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_add);
    buttons->addWidget(m_remove);
    buttons->addStretch(1);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addWidget(m_list, 1);
    layout->addLayout(buttons);
    layout->addWidget(m_details);

    connect(m_add, &QPushButton::clicked, this, &ReferenceImagesPanel::importRequested);
    connect(m_remove, &QPushButton::clicked, this, &ReferenceImagesPanel::removeCurrent);
    connect(m_list, &QListWidget::currentRowChanged, this, &ReferenceImagesPanel::showCurrent);
    connect(m_document, &Document::changed, this, &ReferenceImagesPanel::onDocumentChanged);

    auto edit = [this](auto change) {
        return [this, change] {
            const ReferenceImage *image = current();
            if (m_updating || !image)
                return;
            ReferenceImage changed = *image;
            change(changed);
            if (!(changed == *image))
                commit(changed);
        };
    };
    connect(m_view, &QComboBox::activated, this,
            edit([this](ReferenceImage &i) { i.view = ReferenceView(m_view->currentIndex()); }));
    // A box shows its value rounded: leaving it untouched must not store the rounded value.
    auto boxValue = [](QDoubleSpinBox *box, double current) {
        return box->value() == QString::number(current, 'f', box->decimals()).toDouble()
                   ? current
                   : box->value();
    };
    connect(m_centreX, &QDoubleSpinBox::editingFinished, this,
            edit([this, boxValue](ReferenceImage &i) {
                i.centre.setX(boxValue(m_centreX, i.centre.x()));
            }));
    connect(m_centreY, &QDoubleSpinBox::editingFinished, this,
            edit([this, boxValue](ReferenceImage &i) {
                i.centre.setY(boxValue(m_centreY, i.centre.y()));
            }));
    connect(m_width, &QDoubleSpinBox::editingFinished, this,
            edit([this, boxValue](ReferenceImage &i) { i.width = boxValue(m_width, i.width); }));
    connect(m_visible, &QCheckBox::clicked, this,
            edit([this](ReferenceImage &i) { i.visible = m_visible->isChecked(); }));
    connect(m_locked, &QCheckBox::clicked, this,
            edit([this](ReferenceImage &i) { i.locked = m_locked->isChecked(); }));
    // A slider drag is one undo step: its commands share a drag id and merge.
    connect(m_opacity, &QSlider::sliderPressed, this, [this] { m_dragId = m_nextDragId++; });
    connect(m_opacity, &QSlider::sliderReleased, this, [this] { m_dragId = 0; });
    connect(m_opacity, &QSlider::valueChanged, this, [this](int value) {
        m_opacityValue->setText(tr("%1 %").arg(value));
        const ReferenceImage *image = current();
        if (m_updating || !image || value == qRound(image->opacity * 100.0))
            return;
        ReferenceImage changed = *image;
        changed.opacity = value / 100.0;
        if (!(changed == *image))
            commit(changed, m_opacity->isSliderDown() ? m_dragId : 0);
    });

    retranslateUi();
    rebuildList();
}

void ReferenceImagesPanel::retranslateUi()
{
    m_add->setText(tr("Import…"));
    m_add->setToolTip(tr("Import a sketch (PNG, JPEG, BMP) into the front, side or top view"));
    m_remove->setText(tr("Remove"));
    m_viewLabel->setText(tr("View"));
    m_centreLabel->setText(tr("Centre"));
    m_widthLabel->setText(tr("Width"));
    m_opacityLabel->setText(tr("Opacity"));
    m_visible->setText(tr("Visible"));
    m_locked->setText(tr("Locked"));
    m_locked->setToolTip(tr("A locked sketch cannot be moved or resized"));
    m_view->setItemText(0, tr("Front"));
    m_view->setItemText(1, tr("Side"));
    m_view->setItemText(2, tr("Top"));
    m_centreX->setToolTip(tr("Horizontal centre in the view's plane (X for front and top, Z for "
                             "side)"));
    m_centreY->setToolTip(tr("Vertical centre in the view's plane (Y for front and side, Z for "
                             "top)"));
    rebuildList();
}

void ReferenceImagesPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void ReferenceImagesPanel::onDocumentChanged(const ChangeEvent &event)
{
    if (event.touches(ChangeEvent::ReferenceImages))
        rebuildList();
}

std::uint32_t ReferenceImagesPanel::currentImageId() const
{
    const QListWidgetItem *item = m_list->currentItem();
    return item ? item->data(Qt::UserRole).toUInt() : 0u;
}

void ReferenceImagesPanel::setCurrentImageId(std::uint32_t id)
{
    for (int row = 0; row < m_list->count(); ++row) {
        if (m_list->item(row)->data(Qt::UserRole).toUInt() == id) {
            m_list->setCurrentRow(row);
            return;
        }
    }
}

const ReferenceImage *ReferenceImagesPanel::current() const
{
    return m_document->referenceImage(currentImageId());
}

void ReferenceImagesPanel::rebuildList()
{
    std::uint32_t keep = currentImageId();
    QList<std::uint32_t> before;
    for (int row = 0; row < m_list->count(); ++row)
        before << m_list->item(row)->data(Qt::UserRole).toUInt();
    // A sketch that was just added becomes the current one.
    for (const ReferenceImage &image : m_document->referenceImages()) {
        if (!before.isEmpty() && !before.contains(image.id))
            keep = image.id;
    }
    m_updating = true;
    m_list->clear();
    const QStringList viewNames{tr("Front"), tr("Side"), tr("Top")};
    for (const ReferenceImage &image : m_document->referenceImages()) {
        const QImage decoded = image.decode();
        auto *item = new QListWidgetItem(m_list);
        item->setData(Qt::UserRole, image.id);
        const QString view = viewNames.value(int(image.view));
        if (decoded.isNull()) {
            item->setIcon(QIcon(QStringLiteral(":/icons/image-missing.svg")));
            item->setText(tr("%1 (%2, cannot be shown)").arg(image.name, view));
            item->setToolTip(tr("The image data of %1 cannot be decoded; it is kept in the "
                                "project but not drawn.")
                                 .arg(image.name));
        } else {
            item->setIcon(QPixmap::fromImage(
                decoded.scaled(80, 80, Qt::KeepAspectRatio, Qt::SmoothTransformation)));
            item->setText(tr("%1 (%2)").arg(image.name, view));
            item->setToolTip(tr("%1: %2 × %3 pixels")
                                 .arg(image.name)
                                 .arg(decoded.width())
                                 .arg(decoded.height()));
        }
        if (!image.visible)
            item->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
    }
    m_updating = false;
    setCurrentImageId(keep);
    if (!m_list->currentItem() && m_list->count() > 0)
        m_list->setCurrentRow(0);
    showCurrent();
}

void ReferenceImagesPanel::showCurrent()
{
    if (m_updating)
        return;
    const ReferenceImage *image = current();
    m_details->setEnabled(image != nullptr);
    m_remove->setEnabled(image != nullptr);
    m_problem->hide();
    if (!image)
        return;
    m_updating = true;
    m_view->setCurrentIndex(int(image->view));
    m_centreX->setValue(image->centre.x());
    m_centreY->setValue(image->centre.y());
    m_width->setValue(image->width);
    m_opacity->setValue(qRound(image->opacity * 100.0));
    m_opacityValue->setText(tr("%1 %").arg(m_opacity->value()));
    m_visible->setChecked(image->visible);
    m_locked->setChecked(image->locked);
    // A locked sketch keeps its placement; visibility, opacity and the lock stay editable.
    for (QWidget *w : {static_cast<QWidget *>(m_view), static_cast<QWidget *>(m_centreX),
                       static_cast<QWidget *>(m_centreY), static_cast<QWidget *>(m_width)})
        w->setEnabled(!image->locked);
    if (image->decode().isNull()) {
        m_problem->setText(tr("This image cannot be decoded (the file was damaged or is not an "
                              "image). Remove it and import the sketch again."));
        m_problem->show();
    }
    m_updating = false;
}

void ReferenceImagesPanel::commit(const ReferenceImage &changed, int dragId)
{
    QString error;
    if (!pushCommand(std::make_unique<SetReferenceImageCommand>(m_document, changed, dragId),
                     &error) &&
        !error.isEmpty()) {
        Q_EMIT editRefused(error);
        showCurrent();
    }
}

void ReferenceImagesPanel::removeCurrent()
{
    const std::uint32_t id = currentImageId();
    if (!id)
        return;
    QString error;
    if (!pushCommand(std::make_unique<RemoveReferenceImageCommand>(m_document, id), &error) &&
        !error.isEmpty())
        Q_EMIT editRefused(error);
}

} // namespace marionette
