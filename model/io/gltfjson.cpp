#include "gltfjson.h"

#include <QJsonArray>
#include <QJsonObject>

namespace marionette {

namespace {
constexpr int kMaxDepth = 64;
}

tinygltf::Value toGltfValue(const QJsonValue &value)
{
    switch (value.type()) {
    case QJsonValue::Bool:
        return tinygltf::Value(value.toBool());
    case QJsonValue::Double:
        return tinygltf::Value(value.toDouble());
    case QJsonValue::String:
        return tinygltf::Value(value.toString().toStdString());
    case QJsonValue::Array: {
        const QJsonArray a = value.toArray();
        tinygltf::Value::Array out;
        out.reserve(size_t(a.size()));
        for (const QJsonValue &v : a)
            out.push_back(toGltfValue(v));
        return tinygltf::Value(std::move(out));
    }
    case QJsonValue::Object: {
        const QJsonObject o = value.toObject();
        tinygltf::Value::Object out;
        for (auto it = o.begin(); it != o.end(); ++it)
            out.emplace(it.key().toStdString(), toGltfValue(it.value()));
        return tinygltf::Value(std::move(out));
    }
    default:
        return tinygltf::Value();
    }
}

QJsonValue fromGltfValue(const tinygltf::Value &value, int depth)
{
    if (depth > kMaxDepth)
        return QJsonValue();
    if (value.IsBool())
        return value.Get<bool>();
    if (value.IsNumber())
        return value.GetNumberAsDouble();
    if (value.IsString())
        return QString::fromStdString(value.Get<std::string>());
    if (value.IsArray()) {
        QJsonArray a;
        for (size_t i = 0; i < value.ArrayLen(); ++i)
            a.append(fromGltfValue(value.Get(int(i)), depth + 1));
        return a;
    }
    if (value.IsObject()) {
        QJsonObject o;
        for (const auto &[key, v] : value.Get<tinygltf::Value::Object>())
            o.insert(QString::fromStdString(key), fromGltfValue(v, depth + 1));
        return o;
    }
    return QJsonValue();
}

} // namespace marionette
