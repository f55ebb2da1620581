#pragma once

// What a read → write → read of an MS3D file may change, applied to a file so that the two can
// be compared with ==: the header version becomes 4, the vertex extra sub-version 2 (weights of
// sub-version 1, on the 0..255 scale, are re-encoded as percents), the garbage `extra`/`extra2`
// fields 0, referenceCount is recomputed, and the uninterpreted tail is not written.
// Shared by tst_ms3dwriter and the fuzz target (tests/fuzz), which both check round trips.

#include "model/io/ms3dfile.h"
#include "model/io/ms3dweights.h"

#include <QList>

#include <algorithm>

namespace ms3dtest {

inline marionette::Ms3dFile normalized(marionette::Ms3dFile f)
{
    using namespace marionette;
    if (ms3dWeightScale(f.vertexExtra) != 100) {
        const int scale = ms3dWeightScale(f.vertexExtra);
        for (qsizetype i = 0; i < f.vertices.size(); ++i) {
            const Ms3dEncodedWeights e =
                encodeMs3dInfluences(ms3dVertexInfluences(f, int(i), scale));
            f.vertices[i].boneId = e.boneId;
            Ms3dVertexExtraRecord &r = f.vertexExtra.records[i];
            std::copy(e.boneIds, e.boneIds + 3, r.boneIds);
            std::copy(e.weights, e.weights + 3, r.weights);
        }
    }
    f.version = 4;
    if (f.vertexExtra.present)
        f.vertexExtra.subVersion = 2;
    for (Ms3dVertexExtraRecord &r : f.vertexExtra.records)
        r.extra = r.extra2 = 0;
    QList<int> references(f.vertices.size(), 0);
    for (const Ms3dTriangle &t : f.triangles)
        for (quint16 v : t.vertexIndices)
            ++references[v];
    for (qsizetype i = 0; i < f.vertices.size(); ++i)
        f.vertices[i].referenceCount = quint8(std::min(references[i], 255));
    f.unparsedTail.clear();
    f.unparsedTailOffset = -1;
    return f;
}

} // namespace ms3dtest
