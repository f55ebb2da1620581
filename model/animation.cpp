#include "animation.h"

namespace marionette {

int Animation::rotationKeyCount() const
{
    int n = 0;
    for (const JointKeys &k : keys)
        n += static_cast<int>(k.rotation.size());
    return n;
}

int Animation::translationKeyCount() const
{
    int n = 0;
    for (const JointKeys &k : keys)
        n += static_cast<int>(k.translation.size());
    return n;
}

std::size_t Animation::memoryUsage() const
{
    return sizeof(Animation) + keys.size() * (sizeof(JointId) + sizeof(JointKeys)) +
           std::size_t(rotationKeyCount() + translationKeyCount()) * sizeof(AnimationKey);
}

} // namespace marionette
