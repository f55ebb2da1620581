#pragma once

#include "texturelookup.h"

#include <QStringList>

#include <map>

namespace marionette {

/// The textures of a project, each looked up and decoded once (loadTexture()), with every
/// problem reported once: takeProblems() hands out the messages of failures not reported yet,
/// so a view that asks for a missing texture at every frame shows one message. Clear it when
/// the project, or its folder, changes.
class TextureCache
{
public:
    /// The texture `storedPath` of the project at `projectPath` (from the cache after the first
    /// call). The reference stays valid until clear().
    const TextureLoad &texture(const QString &storedPath, const QString &projectPath);
    /// Messages of the failures since the last call, each failure once.
    QStringList takeProblems();
    void clear();

private:
    std::map<QString, TextureLoad> m_loads; // node-based: references survive inserts
    QStringList m_problems;
};

} // namespace marionette
