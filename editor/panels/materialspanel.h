#pragma once

#include "model/changeevent.h"
#include "model/material.h"
#include "model/modelling/materialoperations.h"

#include <QWidget>

#include <array>

class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;

namespace marionette {

class EditorState;
class ModellingController;
class UserPrompts;

/// The MS3D materials: a list with New and Delete, and for the current material its name
/// (Ms3dNameValidator as typed), ambient, diffuse, specular and emissive colours (a colour
/// dialog through UserPrompts, so tests answer it), shininess (0–128), transparency (MS3D's
/// opacity, 0–1), and its texture and alpha-map files (chosen through UserPrompts, stored
/// relative to the project: setMaterialTexture). Each change is one undo step.
class MaterialsPanel : public QWidget
{
    Q_OBJECT

public:
    MaterialsPanel(EditorState *state, ModellingController *modelling, UserPrompts *prompts,
                   QWidget *parent = nullptr);

    int currentMaterial() const;
    void setCurrentMaterial(int material);

    void addMaterial();
    void removeMaterial();
    /// Asks for colour `slot` (0 ambient, 1 diffuse, 2 specular, 3 emissive) of the current one.
    void chooseColor(int slot);
    void chooseTexture(TextureSlot slot);
    void clearTexture(TextureSlot slot);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void rebuild();
    void showCurrent();
    /// Applies `values` to the current material as one undo step.
    bool applyValues(const Material &values);
    const Material *current() const;
    void documentChanged(const ChangeEvent &event);

    EditorState *m_state;
    ModellingController *m_modelling;
    UserPrompts *m_prompts;
    bool m_updating = false;
    QListWidget *m_list;
    QPushButton *m_add, *m_remove;
    QFormLayout *m_form;
    QLineEdit *m_name;
    QLabel *m_nameProblem;
    std::array<QPushButton *, 4> m_colors{};
    QDoubleSpinBox *m_shininess;
    QDoubleSpinBox *m_transparency;
    QLabel *m_texture, *m_alphaMap;
    QPushButton *m_chooseTexture, *m_clearTexture, *m_chooseAlpha, *m_clearAlpha;
};

} // namespace marionette
