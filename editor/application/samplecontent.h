#pragma once

#include "model/documentcontent.h"

namespace marionette {

/// The document the editor opens when no file is given: the built-in sample humanoid
/// (makeSampleHumanoid()), with its skin weights in the form documents keep them, whole
/// percents (as SetWeightsCommand stores them), so that it can be saved as an MS3D project.
class SampleContent
{
public:
    static DocumentContent make();
};

} // namespace marionette
