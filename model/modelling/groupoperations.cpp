#include "groupoperations.h"

#include "meshsoup.h"
#include "modellingtr.h"
#include "ms3dnames.h"

#include "model/documentcontent.h"
#include "model/meshproperties.h"

#include <QCoreApplication>

#include <algorithm>
#include <numeric>

namespace marionette {

namespace {

bool validGroup(const DocumentContent &content, int group)
{
    return group >= 0 && group < static_cast<int>(content.groups.size());
}

QString noSuchGroup()
{
    return Modelling::tr("The group does not exist.");
}

QStringList groupNames(const std::vector<MeshGroup> &groups)
{
    QStringList names;
    for (const MeshGroup &g : groups)
        names.push_back(g.name);
    return names;
}

/// Drops the marked groups; triangles follow the renumbering (a dropped group has none).
void removeGroups(MeshSoup &soup, const std::vector<std::uint8_t> &drop)
{
    std::vector<int> renumber(soup.groups.size(), -1);
    std::vector<MeshGroup> kept;
    for (size_t g = 0; g < soup.groups.size(); ++g) {
        if (drop[g])
            continue;
        renumber[g] = static_cast<int>(kept.size());
        kept.push_back(soup.groups[g]);
    }
    soup.groups = std::move(kept);
    for (SoupTriangle &t : soup.triangles) {
        if (t.group >= 0 && t.group < static_cast<int>(renumber.size()))
            t.group = renumber[t.group];
    }
}

/// Live triangles of `group`.
std::vector<int> trianglesOf(const MeshSoup &soup, int group)
{
    std::vector<int> out;
    for (size_t t = 0; t < soup.triangles.size(); ++t) {
        if (!soup.triangles[t].removed && soup.triangles[t].group == group)
            out.push_back(static_cast<int>(t));
    }
    return out;
}

/// `name` + "_" + n, the first n ≥ 2 not taken, within 31 characters.
QString numberedName(const QStringList &taken, const QString &name, int from)
{
    const QString stem = storableMs3dName(name);
    for (int n = from;; ++n) {
        const QString suffix = QStringLiteral("_%1").arg(n);
        const QString candidate = stem.left(kMaxMs3dNameLength - suffix.size()) + suffix;
        if (!taken.contains(candidate))
            return candidate;
    }
}

/// Disjoint-set forest over vertex indices (path halving).
int findRoot(std::vector<int> &parent, int v)
{
    while (parent[v] != v) {
        parent[v] = parent[parent[v]];
        v = parent[v];
    }
    return v;
}

} // namespace

QString ms3dCommentProblem(const QString &text)
{
    for (QChar c : text) {
        if (c.unicode() > 0xff)
            return Modelling::tr(
                       "The comment contains '%1', which MS3D files cannot store (they hold "
                       "Latin-1 characters only).")
                .arg(c);
    }
    return {};
}

std::vector<int> facesOfGroup(const DocumentContent &content, int group)
{
    std::vector<int> out;
    const auto faceGroup = meshprops::faceGroup(content.mesh);
    for (size_t f = 0; f < faceGroup.size(); ++f) {
        if (faceGroup[f] == group)
            out.push_back(static_cast<int>(f));
    }
    return out;
}

MeshEditResult regroupFaces(const DocumentContent &content, std::span<const int> faces,
                            const QString &name)
{
    MeshSoup soup(content);
    const std::vector<int> selected = soup.triangleSelection(faces);
    if (selected.empty())
        return MeshEditResult::refused(Modelling::tr("Select the faces for the new group first."));
    if (!name.isEmpty()) {
        if (const QString problem = ms3dNameProblem(name, Ms3dNameKind::Group); !problem.isEmpty())
            return MeshEditResult::refused(problem);
    }
    // The material the faces' groups agree on.
    int material = -2;
    std::vector<std::uint8_t> hadFaces(soup.groups.size(), 0);
    for (size_t t = 0; t < soup.triangles.size(); ++t) {
        const int g = soup.triangles[t].group;
        if (g >= 0 && g < static_cast<int>(hadFaces.size()) && !soup.triangles[t].removed)
            hadFaces[g] = 1;
    }
    for (int t : selected) {
        const int g = soup.triangles[t].group;
        const int m =
            g >= 0 && g < static_cast<int>(soup.groups.size()) ? soup.groups[g].materialIndex : -1;
        material = material == -2 || material == m ? m : -1;
    }
    const int group = soup.addGroup(Modelling::tr("Regroup"), std::max(material, -1));
    if (!name.isEmpty())
        soup.groups[group].name = name;
    for (int t : selected)
        soup.triangles[t].group = group;
    std::vector<std::uint8_t> drop(soup.groups.size(), 0);
    for (size_t g = 0; g < hadFaces.size(); ++g)
        drop[g] = hadFaces[g] && trianglesOf(soup, static_cast<int>(g)).empty();
    const int dropped = static_cast<int>(std::count(drop.begin(), drop.end(), 1));
    removeGroups(soup, drop);
    MeshEditResult result = soup.finish(
        Modelling::tr("Regroup %n face(s)", nullptr, int(selected.size())), {}, selected);
    result.group = group - dropped;
    return result;
}

MeshEditResult splitGroup(const DocumentContent &content, int group)
{
    if (!validGroup(content, group))
        return MeshEditResult::refused(noSuchGroup());
    MeshSoup soup(content);
    const std::vector<int> members = trianglesOf(soup, group);
    std::vector<int> parent(soup.vertices.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (int t : members) {
        const auto &c = soup.triangles[t].corners;
        for (int k = 1; k < 3; ++k)
            parent[findRoot(parent, c[k].vertex)] = findRoot(parent, c[0].vertex);
    }
    // Parts in order of their first triangle; the largest keeps the group.
    std::vector<int> partOfRoot(soup.vertices.size(), -1);
    std::vector<std::vector<int>> parts;
    for (int t : members) {
        const int root = findRoot(parent, soup.triangles[t].corners[0].vertex);
        if (partOfRoot[root] < 0) {
            partOfRoot[root] = static_cast<int>(parts.size());
            parts.emplace_back();
        }
        parts[partOfRoot[root]].push_back(t);
    }
    const QString name = content.groups[group].name;
    if (parts.empty())
        return MeshEditResult::refused(
            Modelling::tr("The group '%1' has no faces to split.").arg(name));
    if (parts.size() < 2)
        return MeshEditResult::refused(
            Modelling::tr(
                "The group '%1' is in one piece; select some of its faces and use Regroup to "
                "split it.")
                .arg(name));
    const auto largest =
        std::max_element(parts.begin(), parts.end(),
                         [](const auto &a, const auto &b) { return a.size() < b.size(); }) -
        parts.begin();
    QStringList taken = groupNames(soup.groups);
    int number = 2;
    for (size_t p = 0; p < parts.size(); ++p) {
        if (static_cast<long>(p) == largest)
            continue;
        MeshGroup copy = content.groups[group];
        copy.name = numberedName(taken, name, number++);
        copy.triangleOrder.clear();
        taken.push_back(copy.name);
        soup.groups.push_back(copy);
        for (int t : parts[p])
            soup.triangles[t].group = static_cast<int>(soup.groups.size()) - 1;
    }
    MeshEditResult result = soup.finish(
        Modelling::tr("Split group %1 into %n part(s)", nullptr, static_cast<int>(parts.size()))
            .arg(name));
    result.group = group;
    return result;
}

MeshEditResult duplicateGroup(const DocumentContent &content, int group)
{
    if (!validGroup(content, group))
        return MeshEditResult::refused(noSuchGroup());
    MeshSoup soup(content);
    const std::vector<int> members = trianglesOf(soup, group);
    MeshGroup copy = content.groups[group];
    copy.name = uniqueMs3dName(groupNames(soup.groups), copy.name);
    copy.triangleOrder.clear();
    soup.groups.push_back(copy);
    const int newGroup = static_cast<int>(soup.groups.size()) - 1;
    std::vector<int> vertexCopy(soup.vertices.size(), -1);
    std::vector<int> newVertices, newTriangles;
    for (int t : members) {
        SoupTriangle tri = soup.triangles[t];
        tri.sourceFace = -1;
        tri.group = newGroup;
        for (SoupCorner &c : tri.corners) {
            if (vertexCopy[c.vertex] < 0) {
                vertexCopy[c.vertex] = soup.addVertex(soup.vertices[c.vertex]);
                newVertices.push_back(vertexCopy[c.vertex]);
            }
            c.vertex = vertexCopy[c.vertex];
        }
        newTriangles.push_back(soup.addTriangle(tri));
    }
    MeshEditResult result =
        soup.finish(Modelling::tr("Duplicate group %1").arg(content.groups[group].name),
                    newVertices, newTriangles);
    result.group = newGroup;
    return result;
}

MeshEditResult deleteGroup(const DocumentContent &content, int group)
{
    if (!validGroup(content, group))
        return MeshEditResult::refused(noSuchGroup());
    MeshSoup soup(content);
    std::vector<int> candidates;
    for (int t : trianglesOf(soup, group)) {
        soup.triangles[t].removed = true;
        for (const SoupCorner &c : soup.triangles[t].corners)
            candidates.push_back(c.vertex);
    }
    soup.removeUnusedVertices(candidates);
    std::vector<std::uint8_t> drop(soup.groups.size(), 0);
    drop[group] = 1;
    removeGroups(soup, drop);
    return soup.finish(Modelling::tr("Delete group %1").arg(content.groups[group].name));
}

MeshEditResult renameGroup(const DocumentContent &content, int group, const QString &name)
{
    if (!validGroup(content, group))
        return MeshEditResult::refused(noSuchGroup());
    const QString old = content.groups[group].name;
    if (name == old)
        return {};
    if (const QString problem = ms3dNameProblem(name, Ms3dNameKind::Group); !problem.isEmpty())
        return MeshEditResult::refused(problem);
    MeshEditResult result =
        MeshEditResult::copyOf(content, Modelling::tr("Rename group %1 to %2").arg(old, name));
    result.part->groups[group].name = name;
    result.group = group;
    return result;
}

MeshEditResult setGroupComment(const DocumentContent &content, int group, const QString &comment)
{
    if (!validGroup(content, group))
        return MeshEditResult::refused(noSuchGroup());
    if (comment == content.groups[group].comment)
        return {};
    if (const QString problem = ms3dCommentProblem(comment); !problem.isEmpty())
        return MeshEditResult::refused(problem);
    MeshEditResult result = MeshEditResult::copyOf(
        content, Modelling::tr("Edit the comment of group %1").arg(content.groups[group].name));
    result.part->groups[group].comment = comment;
    result.group = group;
    return result;
}

MeshEditResult setGroupHidden(const DocumentContent &content, int group, bool hidden)
{
    if (!validGroup(content, group))
        return MeshEditResult::refused(noSuchGroup());
    const std::uint8_t flags = content.groups[group].flags;
    const std::uint8_t wanted = hidden ? (flags | kGroupHidden) : (flags & ~kGroupHidden);
    if (wanted == flags)
        return {};
    const QString &name = content.groups[group].name;
    MeshEditResult result =
        MeshEditResult::copyOf(content, hidden ? Modelling::tr("Hide group %1").arg(name)
                                               : Modelling::tr("Show group %1").arg(name));
    result.part->groups[group].flags = wanted;
    result.group = group;
    return result;
}

MeshEditResult assignMaterial(const DocumentContent &content, int group, int material)
{
    if (!validGroup(content, group))
        return MeshEditResult::refused(noSuchGroup());
    if (material < -1 || material >= static_cast<int>(content.materials.size()))
        return MeshEditResult::refused(Modelling::tr("The material does not exist."));
    if (content.groups[group].materialIndex == material)
        return {};
    const QString &name = content.groups[group].name;
    MeshEditResult result = MeshEditResult::copyOf(
        content, material < 0 ? Modelling::tr("Remove the material of group %1").arg(name)
                              : Modelling::tr("Give group %1 material %2")
                                    .arg(name, content.materials[material].name));
    result.part->groups[group].materialIndex = material;
    result.group = group;
    result.material = material;
    return result;
}

} // namespace marionette
