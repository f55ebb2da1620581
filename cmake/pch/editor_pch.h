// Precompiled for marionette_editor and the editor tests (see cmake/MarionettePch.cmake): the
// model's heavy headers plus Qt Widgets. No Qt3D here: Qt3D types stay in editor/viewport/.
#include "model_pch.h"
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QMainWindow>
#include <QVBoxLayout>
#include <QWidget>
