#pragma once

#include "documentcommand.h"

#include "model/animation.h"

#include <QString>

namespace marionette {

/// Replaces the document's animation (keys, frame rate, frame count, pose library) with another
/// one, typically made by the functions of model/animationedit.h (set or delete keys, store a
/// named pose). Undo swaps the old one back. `text` names the action ("Set key", "Store pose
/// Wave"). Refused (validate()) for a non-finite key, frame rate or current time, a frame rate
/// below 1, or a pose library entry without a unique name or with a frame below 1.
class SetAnimationCommand : public DocumentCommand
{
public:
    SetAnimationCommand(Document *document, const Animation &animation, const QString &text);

    /// Why `animation` cannot be the document's (translated), or an empty string.
    static QString validate(const Animation &animation);

    std::size_t memoryUsage() const override;

protected:
    void apply(DocumentEdit &edit) override;

private:
    Animation m_animation; // the animation the document does not hold
};

} // namespace marionette
