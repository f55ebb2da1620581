#include "setanimationcommand.h"

#include "model/document.h"
#include "model/documentedit.h"

#include <QCoreApplication>

#include <cmath>
#include <set>

namespace marionette {

QString SetAnimationCommand::validate(const Animation &animation)
{
    if (!std::isfinite(animation.fps) || animation.fps < 1.0f ||
        !std::isfinite(animation.currentTime) || animation.totalFrames < 0)
        return QCoreApplication::translate(
            "UndoCommands", "The frame rate must be at least 1 and the frames must be numbers.");
    for (const JointKeys &keys : animation.keys) {
        for (const auto *channel : {&keys.rotation, &keys.translation}) {
            for (const AnimationKey &k : *channel) {
                if (!std::isfinite(k.time) || !std::isfinite(k.value[0]) ||
                    !std::isfinite(k.value[1]) || !std::isfinite(k.value[2]))
                    return QCoreApplication::translate("UndoCommands",
                                                       "An animation key is not a finite number.");
            }
        }
    }
    std::set<QString> names;
    for (const NamedPose &p : animation.namedPoses) {
        if (p.name.trimmed().isEmpty() || p.frame < 1 || !names.insert(p.name).second)
            return QCoreApplication::translate(
                       "UndoCommands", "Pose '%1' needs a unique name and a frame of 1 or more.")
                .arg(p.name);
    }
    return {};
}

SetAnimationCommand::SetAnimationCommand(Document *document, const Animation &animation,
                                         const QString &text)
    : DocumentCommand(document)
{
    setText(text);
    const QString problem = validate(animation);
    if (!problem.isEmpty()) {
        refuse(problem);
        return;
    }
    m_animation = animation;
    if (document->content().animation == animation)
        markNoOp();
}

std::size_t SetAnimationCommand::memoryUsage() const
{
    return DocumentCommand::memoryUsage() + m_animation.memoryUsage();
}

void SetAnimationCommand::apply(DocumentEdit &edit)
{
    edit.swapAnimation(m_animation);
}

} // namespace marionette
