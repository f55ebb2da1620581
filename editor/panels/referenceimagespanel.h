#pragma once

#include <QWidget>

#include <cstdint>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSlider;

namespace marionette {

class Document;
struct ChangeEvent;
struct ReferenceImage;

/// The reference sketches of the project: a list (several per view allowed) and, for the
/// selected one, its view, centre, width, opacity, visibility and lock. Every change is one
/// undo step (a slider drag merges into one); a locked sketch's placement cannot change.
/// Sketches whose image cannot be decoded are listed with a warning.
class ReferenceImagesPanel : public QWidget
{
    Q_OBJECT

public:
    explicit ReferenceImagesPanel(Document *document, QWidget *parent = nullptr);

    /// Id of the selected sketch, 0 when none.
    std::uint32_t currentImageId() const;
    void setCurrentImageId(std::uint32_t id);

    QListWidget *list() const { return m_list; }
    QComboBox *viewBox() const { return m_view; }
    QDoubleSpinBox *centreXBox() const { return m_centreX; }
    QDoubleSpinBox *centreYBox() const { return m_centreY; }
    QDoubleSpinBox *widthBox() const { return m_width; }
    QSlider *opacitySlider() const { return m_opacity; }
    QCheckBox *visibleBox() const { return m_visible; }
    QCheckBox *lockedBox() const { return m_locked; }
    QPushButton *removeButton() const { return m_remove; }

Q_SIGNALS:
    /// The user asked to import a new sketch (the window shows the file dialog).
    void importRequested();
    /// An edit was refused; `message` says why.
    void editRefused(const QString &message);

protected:
    void changeEvent(QEvent *event) override;

private:
    void onDocumentChanged(const ChangeEvent &event);
    void rebuildList();
    void showCurrent();
    const ReferenceImage *current() const;
    void commit(const ReferenceImage &changed, int dragId = 0);
    void removeCurrent();
    void retranslateUi();

    Document *m_document;
    QListWidget *m_list;
    QPushButton *m_add;
    QPushButton *m_remove;
    QWidget *m_details;
    QLabel *m_viewLabel, *m_centreLabel, *m_widthLabel, *m_opacityLabel;
    QComboBox *m_view;
    QDoubleSpinBox *m_centreX;
    QDoubleSpinBox *m_centreY;
    QDoubleSpinBox *m_width;
    QSlider *m_opacity;
    QLabel *m_opacityValue;
    QCheckBox *m_visible;
    QCheckBox *m_locked;
    QLabel *m_problem;
    int m_dragId = 0;
    int m_nextDragId = 1;
    bool m_updating = false;
};

} // namespace marionette
