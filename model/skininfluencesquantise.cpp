// SkinInfluences::quantisedToPercent() goes through the MS3D weight codec itself, so that the
// document's weights are exactly what a save and reload produce (one rule, one implementation).
#include "skininfluences.h"

#include "io/ms3dweights.h"

namespace marionette {

SkinInfluences SkinInfluences::quantisedToPercent() const
{
    const int n = count();
    if (n == 0)
        return {};
    // The codec works on joint indices 0..127; slots 0..3 stand in for this vertex's joints.
    Ms3dInfluence influenceSlots[kMaxInfluences];
    for (int i = 0; i < n; ++i)
        influenceSlots[i] = {i, weights[i]};
    const Ms3dEncodedWeights encoded = encodeMs3dInfluences(influenceSlots, n);
    Ms3dVertexExtraRecord extra;
    for (int k = 0; k < 3; ++k) {
        extra.boneIds[k] = encoded.boneIds[k];
        extra.weights[k] = encoded.weights[k];
    }
    const Ms3dInfluences decoded = decodeMs3dInfluences(encoded.boneId, &extra, 100);
    SkinInfluences result;
    for (int i = 0; i < decoded.count; ++i) {
        result.joints[i] = joints[decoded.items[i].joint];
        result.weights[i] = decoded.items[i].weight;
    }
    return result;
}

} // namespace marionette
