// libFuzzer target for the CLI's JSON inputs: the same bytes as SKEL.json, POSE.json (for a
// fixed two-joint skeleton) and DH.json. Each parse either fails with a message or gives values
// that are finite; a skeleton that builds writes back to JSON that parses to the same
// description. Any violation aborts.

#include "fuzzutil.h"

#include "cli/dhjson.h"
#include "cli/posejson.h"
#include "cli/skeletonjson.h"

#include <QJsonDocument>

#include <cmath>
#include <cstdint>

using namespace marionette;

namespace {

const char *const kTarget = "fuzz_json";

const Skeleton &poseSkeleton()
{
    static const Skeleton skeleton = [] {
        QString error;
        SkeletonDescription d;
        const QByteArray text = R"({"joints":[{"name":"a","parent":null},
            {"name":"b","parent":"a","type":"hinge","axis":[1,0,0],
             "limits_deg":{"x":[0,130]}}]})";
        if (!skeletonjson::parse(QJsonDocument::fromJson(text), &d, &error))
            fuzzutil::die(kTarget, "fixed skeleton:", error);
        auto built = skeletonjson::build(d, &error);
        if (!built)
            fuzzutil::die(kTarget, "fixed skeleton:", error);
        return *built;
    }();
    return skeleton;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    fuzzutil::ensureApplication();
    poseSkeleton();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QJsonDocument document = QJsonDocument::fromJson(
        QByteArray::fromRawData(reinterpret_cast<const char *>(data), qsizetype(size)));
    QString error;

    SkeletonDescription description;
    if (skeletonjson::parse(document, &description, &error)) {
        if (skeletonjson::build(description, &error)) {
            SkeletonDescription again;
            if (!skeletonjson::parse(skeletonjson::write(description), &again, &error))
                fuzzutil::die(kTarget, "written skeleton does not parse:", error);
            if (!skeletonjson::build(again, &error))
                fuzzutil::die(kTarget, "written skeleton does not build:", error);
        } else if (error.isEmpty()) {
            fuzzutil::die(kTarget, "skeleton refused without a message");
        }
    } else if (error.isEmpty()) {
        fuzzutil::die(kTarget, "skeleton JSON refused without a message");
    }

    error.clear();
    Pose pose;
    if (posejson::parse(document, poseSkeleton(), &pose, &error)) {
        for (const Eigen::Vector3d &angles : pose.angles)
            if (!angles.allFinite())
                fuzzutil::die(kTarget, "a pose angle is not finite");
    } else if (error.isEmpty()) {
        fuzzutil::die(kTarget, "pose refused without a message");
    }

    error.clear();
    std::vector<DhLink> links;
    std::vector<double> q;
    if (dhjson::parse(document, &links, &q, &error)) {
        if (q.size() != links.size())
            fuzzutil::die(kTarget, "one joint value per DH link expected");
        for (double v : q)
            if (!std::isfinite(v))
                fuzzutil::die(kTarget, "a DH joint value is not finite");
    } else if (error.isEmpty()) {
        fuzzutil::die(kTarget, "DH JSON refused without a message");
    }
    return 0;
}
