// Placeholder until the format lands: registers nothing yet.
#include "formatregistry.h"

namespace marionette {

void registerOpenMeshFormats(std::vector<std::unique_ptr<FileFormat>> &)
{
}

} // namespace marionette
