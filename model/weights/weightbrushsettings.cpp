#include "weightbrushsettings.h"

#include <QCoreApplication>

#include <cmath>

namespace marionette {

QString WeightBrushSettings::validate() const
{
    if (!std::isfinite(radius) || radius <= 0.0)
        return QCoreApplication::translate("WeightBrush",
                                           "The brush radius must be a positive number.");
    if (!std::isfinite(strength) || strength < 0.0 || strength > 1.0)
        return QCoreApplication::translate("WeightBrush",
                                           "The brush strength must be between 0 and 1.");
    if (!std::isfinite(weight) || weight < 0.0 || weight > 1.0)
        return QCoreApplication::translate("WeightBrush",
                                           "The brush weight must be between 0 and 1.");
    // Below 1 % of the radius a fast stroke would make thousands of dabs per mouse move.
    if (!std::isfinite(spacing) || spacing < 0.01 || spacing > 10.0)
        return QCoreApplication::translate(
            "WeightBrush", "The brush spacing must be between 0.01 and 10 times the radius.");
    return {};
}

} // namespace marionette
