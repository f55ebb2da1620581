#pragma once

#include <QObject>
#include <QString>

namespace marionette {

class Document;
class EditorState;
class UserPrompts;

/// The Skeleton menu's one-shot edits: insert an H-Anim template, place at origin, add a child
/// joint, delete the selected joints. Each is one undo step; refusals go to UserPrompts.
class SkeletonController : public QObject
{
    Q_OBJECT

public:
    SkeletonController(EditorState *state, UserPrompts *prompts, QObject *parent = nullptr);

    /// Inserts template `id` ("loa1", "loa2", "loa3", "paper14"), replacing the skeleton after
    /// asking when there is one.
    bool insertTemplate(const QString &id);
    /// Fits the skeleton to the mesh in the H-Anim frame (metres, feet on the ground, facing +Z).
    bool placeAtOrigin();
    /// Adds a joint under the current one (a root when none is selected) and selects it.
    bool addChildJoint();
    /// Removes the selected joints; their children move to their parents.
    bool deleteSelectedJoints();

Q_SIGNALS:
    void statusMessage(const QString &message);

private:
    void refused(const QString &title, const QString &error);

    EditorState *m_state;
    Document *m_document;
    UserPrompts *m_prompts;
};

} // namespace marionette
