#include "mesheditresult.h"

#include "model/documentcontent.h"

namespace marionette {

MeshEditResult MeshEditResult::refused(const QString &reason)
{
    MeshEditResult result;
    result.error = reason;
    return result;
}

MeshEditResult MeshEditResult::copyOf(const DocumentContent &content, const QString &text)
{
    MeshEditResult result;
    result.text = text;
    result.part = std::make_unique<MeshPart>();
    result.part->mesh = content.mesh;
    result.part->groups = content.groups;
    result.part->materials = content.materials;
    return result;
}

} // namespace marionette
