#include "texturecache.h"

namespace marionette {

const TextureLoad &TextureCache::texture(const QString &storedPath, const QString &projectPath)
{
    const QString key = projectPath + QLatin1Char('\n') + storedPath;
    auto it = m_loads.find(key);
    if (it == m_loads.end()) {
        it = m_loads.emplace(key, loadTexture(storedPath, projectPath)).first;
        if (!it->second.error.isEmpty())
            m_problems.push_back(it->second.error);
    }
    return it->second;
}

QStringList TextureCache::takeProblems()
{
    QStringList out;
    out.swap(m_problems);
    return out;
}

void TextureCache::clear()
{
    m_loads.clear();
    m_problems.clear();
}

} // namespace marionette
