#pragma once

#include <QCoreApplication>

namespace marionette {

/// Gives the modelling operations' messages and undo texts the translation context "Modelling"
/// (Modelling::tr(), which lupdate reads as such; a plain tr() in a free function has none).
class Modelling
{
    Q_DECLARE_TR_FUNCTIONS(Modelling)
};

} // namespace marionette
