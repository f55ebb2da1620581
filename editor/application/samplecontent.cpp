#include "editor/application/samplecontent.h"

#include "model/hanim/samplehumanoid.h"
#include "model/meshproperties.h"

namespace marionette {

DocumentContent SampleContent::make()
{
    DocumentContent content = makeSampleHumanoid();
    // The generator blends weights as floats; the MS3D writer refuses anything but whole
    // percents. Quantising here is what every weight edit does, and is idempotent should the
    // generator quantise itself one day.
    for (SkinInfluences &weights : meshprops::weights(content.mesh))
        weights = weights.quantisedToPercent();
    return content;
}

} // namespace marionette
