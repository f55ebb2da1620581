#pragma once

#include "model/changeevent.h"
#include "model/modelling/texturecache.h"

#include <QWidget>

class QButtonGroup;
class QLabel;
class QRadioButton;

namespace marionette {

class EditorState;
class ModellingController;
class UvCanvas;

/// A simple texture-coordinate editor: the texture of the selected faces' material with their
/// UV triangles drawn over it; a drag moves, scales or rotates the selected corners' UVs (the
/// mode buttons), one undo step per drag (moveUvs, scaleUvs, rotateUvs).
class UvEditorPanel : public QWidget
{
    Q_OBJECT

public:
    UvEditorPanel(EditorState *state, ModellingController *modelling, QWidget *parent = nullptr);

    UvCanvas *canvas() const { return m_canvas; }
    /// Re-reads the selection and its UVs.
    void refresh();

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void documentChanged(const ChangeEvent &event);

    EditorState *m_state;
    ModellingController *m_modelling;
    UvCanvas *m_canvas;
    QLabel *m_info;
    QRadioButton *m_move, *m_scale, *m_rotate;
    TextureCache m_textures;
};

} // namespace marionette
