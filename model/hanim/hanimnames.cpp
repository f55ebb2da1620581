#include "hanimnames.h"

#include <QFile>
#include <QHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

// See hanimtemplate.cpp: the resource must be referenced for a static library.
static void initHanimNameResources()
{
    Q_INIT_RESOURCE(hanim);
}

namespace marionette::hanim {

namespace {

struct NameTable
{
    QHash<QString, QString> aliasToName;
    QHash<QString, int> loa;
};

/// Built once from the generated resource :/hanim/names.json (all 146 H-Anim 2.0 joints with
/// their 1.1 names and X3D aliases); an alias claimed by two joints is dropped as ambiguous.
const NameTable &table()
{
    static const NameTable t = [] {
        initHanimNameResources();
        NameTable t;
        QFile file(QStringLiteral(":/hanim/names.json"));
        if (!file.open(QIODevice::ReadOnly))
            return t;
        const QJsonArray joints = QJsonDocument::fromJson(file.readAll())
                                      .object()
                                      .value(QLatin1String("joints"))
                                      .toArray();
        QHash<QString, int> claims;
        for (const QJsonValue &v : joints) {
            const QJsonObject o = v.toObject();
            const QString name = o.value(QLatin1String("name")).toString();
            if (name.isEmpty())
                continue;
            t.aliasToName.insert(name, name);
            t.loa.insert(name, o.value(QLatin1String("loa")).toInt(-1));
        }
        for (const QJsonValue &v : joints) {
            const QJsonObject o = v.toObject();
            const QString name = o.value(QLatin1String("name")).toString();
            for (const QJsonValue &a : o.value(QLatin1String("aliases")).toArray()) {
                const QString alias = a.toString();
                if (alias.isEmpty() || t.loa.contains(alias))
                    continue; // never let an alias shadow a real 2.0 name
                if (++claims[alias] == 1)
                    t.aliasToName.insert(alias, name);
                else
                    t.aliasToName.remove(alias);
            }
        }
        return t;
    }();
    return t;
}

} // namespace

bool isJointName(QStringView name)
{
    return table().loa.contains(name.toString());
}

QString jointNameForAlias(QStringView alias)
{
    return table().aliasToName.value(alias.toString());
}

int jointLoa(QStringView name)
{
    return table().loa.value(name.toString(), -1);
}

bool isLeftSide(QStringView name)
{
    return name.startsWith(QLatin1String("l_"));
}

bool isRightSide(QStringView name)
{
    return name.startsWith(QLatin1String("r_"));
}

QString mirrorName(QStringView name)
{
    if (isLeftSide(name))
        return QStringLiteral("r_") + name.mid(2).toString();
    if (isRightSide(name))
        return QStringLiteral("l_") + name.mid(2).toString();
    return name.toString();
}

} // namespace marionette::hanim
