#include "jointtype.h"

namespace marionette {

std::string_view jointTypeName(JointType type)
{
    switch (type) {
    case JointType::Ball:
        return "ball";
    case JointType::Hinge:
        return "hinge";
    case JointType::Fixed:
        return "fixed";
    }
    return "ball";
}

std::optional<JointType> jointTypeFromName(std::string_view name)
{
    if (name == "ball")
        return JointType::Ball;
    if (name == "hinge")
        return JointType::Hinge;
    if (name == "fixed")
        return JointType::Fixed;
    return std::nullopt;
}

int degreesOfFreedom(JointType type)
{
    switch (type) {
    case JointType::Ball:
        return 3;
    case JointType::Hinge:
        return 1;
    case JointType::Fixed:
        return 0;
    }
    return 0;
}

} // namespace marionette
