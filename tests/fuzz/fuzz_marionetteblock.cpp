// libFuzzer target for the Marionette block in the MS3D model comment. Any comment splits into
// the user's text and the block without failing the load; what was read encodes again, and the
// encoded block reads back to the same data (a fixed point), so a damaged block degrades once
// and then stays. Any violation aborts.

#include "fuzzutil.h"

#include "model/io/marionetteblock.h"

#include <cmath>
#include <cstdint>

using namespace marionette;

namespace {

const char *const kTarget = "fuzz_marionetteblock";

bool same(const MarionetteBlock &a, const MarionetteBlock &b)
{
    if (a.hanimTemplate != b.hanimTemplate || a.inHanimFrame != b.inHanimFrame ||
        !(a.unitsPerMetre == b.unitsPerMetre) || a.joints.size() != b.joints.size() ||
        !(a.referenceImages == b.referenceImages))
        return false;
    for (size_t i = 0; i < a.joints.size(); ++i) {
        const MarionetteJointData &x = a.joints[i], &y = b.joints[i];
        if (x.name != y.name || x.hanimName != y.hanimName || x.type != y.type ||
            x.axis != y.axis || x.pose != y.pose || x.offset != y.offset ||
            x.restRotation != y.restRotation)
            return false;
        for (int k = 0; k < 3; ++k) {
            if (!(x.limits.axis[k].min == y.limits.axis[k].min) ||
                !(x.limits.axis[k].max == y.limits.axis[k].max))
                return false;
        }
    }
    return true;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    fuzzutil::ensureApplication();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QByteArray comment(reinterpret_cast<const char *>(data), qsizetype(size));
    QByteArray user;
    MarionetteBlock block;
    QStringList warnings;
    if (!MarionetteBlock::extract(comment, &user, &block, &warnings)) {
        if (user != comment)
            fuzzutil::die(kTarget, "a comment without a block lost text");
        return 0;
    }
    if (user.size() > comment.size())
        fuzzutil::die(kTarget, "the user's text grew");
    for (const MarionetteJointData &j : block.joints) {
        if (!j.axis.allFinite() || !j.pose.allFinite() || !j.offset.allFinite() ||
            !j.restRotation.allFinite())
            fuzzutil::die(kTarget, "a joint value is not finite:", j.name);
    }
    if (!std::isfinite(block.unitsPerMetre) || !(block.unitsPerMetre > 0))
        fuzzutil::die(kTarget, "units per metre not a positive number");
    const QByteArray joined = MarionetteBlock::join(user, block.encode());
    QByteArray user2;
    MarionetteBlock again;
    QStringList warnings2;
    if (!MarionetteBlock::extract(joined, &user2, &again, &warnings2))
        fuzzutil::die(kTarget, "an encoded block was not found again");
    if (user2 != user)
        fuzzutil::die(kTarget, "the user's text changed on a second round");
    if (!same(again, block))
        fuzzutil::die(kTarget, "encode → extract is not a fixed point",
                      warnings2.join(QLatin1Char(' ')));
    return 0;
}
