#include "mesheditresult.h"

namespace marionette {

MeshEditResult MeshEditResult::refused(const QString &reason)
{
    MeshEditResult result;
    result.error = reason;
    return result;
}

} // namespace marionette
