#pragma once

#include "tinygltf.h"

#include <QJsonValue>

namespace marionette {

/// Qt JSON to tinygltf's extras value and back (numbers always as doubles, so that 32-bit ids
/// and float bits survive: tinygltf keeps JSON integers as int). `depth` guards the recursion;
/// deeper values become null (the reader refuses such nesting before it parses anything).
tinygltf::Value toGltfValue(const QJsonValue &value);
QJsonValue fromGltfValue(const tinygltf::Value &value, int depth = 0);

} // namespace marionette
