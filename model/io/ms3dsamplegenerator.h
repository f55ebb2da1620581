#pragma once

#include "model/io/ms3dfile.h"

namespace marionette {

/// Shape and content of a generated rigged MS3D model (see generateMs3dSample).
struct Ms3dSampleOptions
{
    int rings = 160;       ///< around the torus' main circle (≥ 3)
    int segments = 100;    ///< around the tube (≥ 3); vertices = rings × segments
    int joints = 32;       ///< a chain around the main circle (0..128)
    int keysPerJoint = 30; ///< rotation keys per joint; translation keys get half as many
    int groups = 8;        ///< ring ranges, one group each (1..255, at most rings)
    int materials = 2;     ///< groups use them in turn; 0 = every group has material -1
    bool comments = true;  ///< a comment of each of the four kinds
};

/// A deterministic, valid, fully featured MS3D file: a torus of rings × segments vertices and
/// 2 × rings × segments triangles (the defaults give 16,000 and 32,000), skinned to a joint
/// chain with 1 to 4 influences per vertex (1.8 weights, vertex extra sub-version 2), keys on
/// every joint, joint colours, model extras, some hidden vertices and triangles. It is the model
/// of the MS3D benchmarks (raw codec and document level) and of generated-data tests.
Ms3dFile generateMs3dSample(const Ms3dSampleOptions &options = {});

} // namespace marionette
