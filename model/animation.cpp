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

} // namespace marionette
