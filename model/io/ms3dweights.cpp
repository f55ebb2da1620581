#include "ms3dweights.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace marionette {

namespace {

/// One influence on its way to whole percents: the share is numerator / denominator.
struct Share
{
    int joint;
    double weight; // the sort key before rounding
    int percent;
};

/// Largest-remainder rounding of shares[0..n) (in slot order) to whole percents summing to
/// 100; shares that round to 0 are removed and the rest rounded again. exact(i) gives share i's
/// floor and remainder. The order of the shares is kept. Returns the number kept; *lost counts
/// the removed ones.
template <typename Exact> int roundToPercents(Share *shares, int n, Exact exact, int *lost)
{
    while (n > 0) {
        double remainders[Ms3dLimits::MaxJoints];
        int sum = 0;
        for (int i = 0; i < n; ++i) {
            const auto [floor, remainder] = exact(shares, n, i);
            shares[i].percent = floor;
            remainders[i] = remainder;
            sum += floor;
        }
        // Ties go to the earlier slot, so equal inputs give the same result every time.
        for (int deficit = 100 - sum; deficit > 0; --deficit) {
            int best = 0;
            for (int i = 1; i < n; ++i)
                if (remainders[i] > remainders[best])
                    best = i;
            ++shares[best].percent;
            remainders[best] = -1;
        }
        int kept = 0;
        for (int i = 0; i < n; ++i)
            if (shares[i].percent > 0)
                shares[kept++] = shares[i];
        if (kept == n)
            break;
        *lost += n - kept;
        n = kept;
    }
    return n;
}

/// Keeps the 4 strongest of shares[0..n) in their order (of equal weights the later ones go
/// first). Returns the number kept.
int keepStrongest(Share *shares, int n, int keep)
{
    while (n > keep) {
        int weakest = n - 1;
        for (int i = n - 2; i >= 0; --i)
            if (shares[i].weight < shares[weakest].weight)
                weakest = i;
        for (int i = weakest; i + 1 < n; ++i)
            shares[i] = shares[i + 1];
        --n;
    }
    return n;
}

} // namespace

int ms3dWeightScale(const Ms3dVertexExtra &extra)
{
    if (!extra.present || extra.subVersion != 1)
        return 100;
    for (const Ms3dVertexExtraRecord &r : extra.records)
        if (int(r.weights[0]) + r.weights[1] + r.weights[2] > 100)
            return 255;
    return 100;
}

Ms3dInfluences decodeMs3dInfluences(qint8 boneId, const Ms3dVertexExtraRecord *extra, int scale)
{
    Ms3dInfluences result;
    if (boneId < 0) // rule 7: an unskinned vertex
        return result;
    int joints[4] = {boneId, -1, -1, -1};
    int stored[4] = {scale, 0, 0, 0}; // rule 3: all-zero (or no record) = 100 % on boneId
    if (extra && (extra->weights[0] | extra->weights[1] | extra->weights[2]) != 0) {
        for (int k = 0; k < 3; ++k) {
            joints[k + 1] = extra->boneIds[k];
            stored[k] = extra->weights[k];
        }
        stored[3] = scale - (stored[0] + stored[1] + stored[2]); // rule 4
    }
    // Rules 1, 5 and 8: every valid slot with a positive weight; duplicates merged.
    Share shares[4];
    int n = 0;
    for (int k = 0; k < 4; ++k) {
        if (joints[k] < 0 || stored[k] <= 0)
            continue;
        int s = 0;
        while (s < n && shares[s].joint != joints[k])
            ++s;
        if (s == n)
            shares[n++] = Share{joints[k], 0, 0};
        shares[s].weight += stored[k];
    }
    if (n == 0)
        return result;
    // Rule 8: the valid slots' shares of their total, on the whole-percent grid (exact integer
    // largest remainder). For an ordinary record (total = 100) this is the stored percent.
    int lost = 0;
    n = roundToPercents(
        shares, n,
        [](const Share *s, int count, int i) {
            int total = 0; // of the shares still in the running
            for (int k = 0; k < count; ++k)
                total += int(s[k].weight);
            const int scaled = int(s[i].weight) * 100;
            return std::pair<int, double>(scaled / total, double(scaled % total) / total);
        },
        &lost);
    result.count = n;
    for (int i = 0; i < n; ++i)
        result.items[i] = Ms3dInfluence{shares[i].joint, float(shares[i].percent) / 100.0f};
    return result;
}

Ms3dInfluences ms3dVertexInfluences(const Ms3dFile &file, int vertex, int scale)
{
    const Ms3dVertexExtraRecord *extra =
        file.vertexExtra.present && vertex < file.vertexExtra.records.size()
            ? &file.vertexExtra.records[vertex]
            : nullptr;
    return decodeMs3dInfluences(file.vertices[vertex].boneId, extra, scale);
}

Ms3dEncodedWeights encodeMs3dInfluences(const Ms3dInfluence *influences, int count, int *dropped)
{
    // Merge by joint (0..127 is everything a signed byte index can hold), in the order given:
    // the slots keep the influences' order (a file's order survives a round trip).
    int slotOf[Ms3dLimits::MaxJoints];
    std::fill(slotOf, slotOf + Ms3dLimits::MaxJoints, -1);
    Share shares[Ms3dLimits::MaxJoints];
    int n = 0;
    for (int i = 0; i < count; ++i) {
        const Ms3dInfluence &in = influences[i];
        if (in.joint < 0 || in.joint >= Ms3dLimits::MaxJoints || !std::isfinite(in.weight) ||
            in.weight <= 0)
            continue;
        if (slotOf[in.joint] < 0) {
            slotOf[in.joint] = n;
            shares[n++] = Share{in.joint, 0, 0};
        }
        shares[slotOf[in.joint]].weight += in.weight;
    }
    int lost = 0;
    if (n > 4) { // keep the 4 strongest
        lost += n - 4;
        n = keepStrongest(shares, n, 4);
    }
    n = roundToPercents(
        shares, n,
        [](const Share *s, int count, int i) {
            double total = 0;
            for (int k = 0; k < count; ++k)
                total += s[k].weight;
            const double exact = s[i].weight * 100.0 / total;
            const double floor = std::floor(exact);
            return std::pair<int, double>(int(floor), exact - floor);
        },
        &lost);
    if (dropped)
        *dropped = lost;

    Ms3dEncodedWeights out;
    if (n == 0)
        return out;
    out.boneId = qint8(shares[0].joint);
    if (n == 1) {
        out.weights[0] = 100;
        return out;
    }
    for (int i = 1; i < n; ++i)
        out.boneIds[i - 1] = qint8(shares[i].joint);
    // Slot 3's weight is implied by the remainder, so only the first three are stored.
    for (int i = 0; i < std::min(n, 3); ++i)
        out.weights[i] = quint8(shares[i].percent);
    return out;
}

Ms3dEncodedWeights encodeMs3dInfluences(const Ms3dInfluences &influences, int *dropped)
{
    return encodeMs3dInfluences(influences.items.data(), influences.count, dropped);
}

} // namespace marionette
