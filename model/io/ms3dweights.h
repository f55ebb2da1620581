#pragma once

// The MS3D vertex weight rules (format doc §5.3) as pure functions.
//
// Decoding, for one vertex (base boneId + the vertex extra record, if any):
// 1. -1 means "no bone" (any negative index is treated the same way).
// 2. Stored weights are percents (full scale 100) for sub-versions 2 and 3.
// 3. All three stored weights zero = the legacy encoding: 100 % on boneId. A file without a
//    vertex extra block always means that.
// 4. The 4th weight (bone boneIds[2]) is implied: full scale − (w0 + w1 + w2).
// 5. Slot rule: every slot whose bone is valid and whose weight is positive counts, even after
//    a gap (Irrlicht and Blender). MilkShape's viewer stops at the first empty slot instead;
//    both give the same result on every sample (our writer never leaves gaps), and checking
//    every slot never throws away a weight the file gives to a real bone.
// 6. Sub-version 1 scale: 255 when some vertex's w0+w1+w2 exceeds 100, else 100 (heuristic of
//    the format doc; the only sample has all-zero weights).
// 7. boneId = -1 means the vertex is unskinned: no influences at all, whatever the extra
//    bones say (MilkShape's viewer and Blender agree on this).
// 8. The same joint in two slots is one influence (weights summed). The effective weights are
//    the valid slots' shares of their own total, rounded to whole percents summing to 100
//    (largest remainder, exact integer arithmetic): an ordinary record (valid slots summing to
//    100) decodes to exactly its stored percents; a record whose valid slots do not add up to
//    full scale (Woman4 has vertices summing to 99; a weight on a -1 slot; a sum above 100;
//    the 0..255 scale) is read as the valid slots' proportions, rather than the viewer's
//    shrink towards the origin. Decoded weights are therefore always k/100.
// Influences come out in the file's slot order (boneId, then boneIds[0..2]; a repeated joint
// where it first appears): MilkShape's order is the user's, and a round trip keeps it.
//
// Encoding follows "Writing weights (recommended)" except for the order: whole percents summing
// to exactly 100 (largest-remainder rounding, ties to the earlier slot), the influences in the
// order given (the first in boneId, then boneIds[0..2]) with no gaps, unused slots -1 / 0, a
// single bone as (100,0,0), a 4th influence only through a positive remainder; influences beyond
// 4 (the weakest) and those rounding to 0 are dropped and the rest renormalised. New weights
// come strongest first (SkinInfluences::fromPairs()), which is the recommended order for
// readers that only look at boneId. Because decoded weights are whole percents summing to 100,
// decode(encode(decode(x))) == decode(x) holds exactly for every record, and
// encode(decode(encode(y))) == encode(y) for any input y.

#include "model/io/ms3dfile.h"

#include <array>

namespace marionette {

/// One bone influence: a joint index (0..127) and a weight in (0, 1] (k/100 when decoded).
struct Ms3dInfluence
{
    int joint = -1;
    float weight = 0;
    bool operator==(const Ms3dInfluence &) const = default;
};

/// Up to 4 influences of one vertex, in slot order.
struct Ms3dInfluences
{
    int count = 0;
    std::array<Ms3dInfluence, 4> items{};
    bool operator==(const Ms3dInfluences &other) const
    {
        if (count != other.count)
            return false;
        for (int i = 0; i < count; ++i)
            if (!(items[i] == other.items[i]))
                return false;
        return true;
    }
};

/// The stored weights of one vertex in MS3D form: boneId (vertex record) + the extra record.
struct Ms3dEncodedWeights
{
    qint8 boneId = -1;
    qint8 boneIds[3] = {-1, -1, -1};
    quint8 weights[3] = {0, 0, 0};
    bool operator==(const Ms3dEncodedWeights &) const = default;
};

/// Full scale of the stored weights of a vertex extra block: 100, or 255 for a sub-version 1
/// block in which some vertex's three weights sum to more than 100 (rule 6).
int ms3dWeightScale(const Ms3dVertexExtra &extra);

/// Effective influences of one vertex; extra is null when the file has no vertex extra block.
Ms3dInfluences decodeMs3dInfluences(qint8 boneId, const Ms3dVertexExtraRecord *extra,
                                    int scale = 100);

/// Effective influences of vertex `vertex` of a file (scale as from ms3dWeightScale).
Ms3dInfluences ms3dVertexInfluences(const Ms3dFile &file, int vertex, int scale);

/// Encodes any number of influences (joint, weight), keeping their order. Joints outside 0..127
/// and weights that are not finite and positive are ignored; duplicates are merged. *dropped (if
/// given) is set to the number of influences that did not fit (beyond 4, or rounding to 0 %).
Ms3dEncodedWeights encodeMs3dInfluences(const Ms3dInfluence *influences, int count,
                                        int *dropped = nullptr);

/// Convenience overload for decoded influences.
Ms3dEncodedWeights encodeMs3dInfluences(const Ms3dInfluences &influences, int *dropped = nullptr);

} // namespace marionette
