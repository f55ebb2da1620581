#include "dhtable.h"

#include "rotation.h"
#include "skeleton.h"

#include <cmath>
#include <numbers>

namespace marionette {

namespace {

constexpr double kQuarterTurn = std::numbers::pi / 2.0;

// The four primitive factors a standard DH row is made of, in row order.
enum class Kind : int { Rz = 0, Tz = 1, Tx = 2, Rx = 3 };

struct Primitive
{
    Kind kind;
    double value;
    DhLinkSource source; // non-fixed only for a variable Rz
};

class PrimitiveList
{
public:
    void constant(Kind kind, double value)
    {
        if (value != 0.0)
            m_items.push_back({kind, value, {}});
    }
    void variable(int joint, int axis, double offset = 0.0)
    {
        m_items.push_back({Kind::Rz, offset, {joint, axis}});
    }
    // Translation by an arbitrary vector: Tz, Tx, and Ty(y) = Rz(90°)·Tx(y)·Rz(-90°).
    void translation(const Eigen::Vector3d &t)
    {
        constant(Kind::Tz, t.z());
        constant(Kind::Tx, t.x());
        if (t.y() != 0.0) {
            constant(Kind::Rz, kQuarterTurn);
            constant(Kind::Tx, t.y());
            constant(Kind::Rz, -kQuarterTurn);
        }
    }
    // A rotation matrix as Z-X-Z Euler angles, Rz(a)·Rx(b)·Rz(c).
    void rotation(const Eigen::Matrix3d &r)
    {
        const double sb = std::hypot(r(0, 2), r(1, 2));
        const double b = std::atan2(sb, r(2, 2));
        // Third column of Rz(a)·Rx(b)·Rz(c) is (sa·sb, -ca·sb, cb). When sb vanishes, a and c
        // turn about the same axis; any a works because c is solved from what is left.
        const double a = sb > 1e-9 ? std::atan2(r(0, 2), -r(1, 2)) : 0.0;
        // c from the residual Rx(-b)·Rz(-a)·R, a pure Rz(c) (stable even if a is imprecise).
        const Eigen::Matrix3d rest = rotationX(-b) * rotationZ(-a) * r;
        const double c = std::atan2(rest(1, 0), rest(0, 0));
        constant(Kind::Rz, a);
        constant(Kind::Rx, b);
        constant(Kind::Rz, c);
    }
    // Rotation about the local y axis by a pose angle: Ry(θ) = Rx(-90°)·Rz(θ)·Rx(90°).
    void variableY(int joint)
    {
        constant(Kind::Rx, -kQuarterTurn);
        variable(joint, 1);
        constant(Kind::Rx, kQuarterTurn);
    }
    // Rotation about the local x axis: Rx(θ) = Ry(90°)·Rz(θ)·Ry(-90°), Ry(±90°) as above.
    void variableX(int joint)
    {
        constant(Kind::Rx, -kQuarterTurn);
        constant(Kind::Rz, kQuarterTurn);
        constant(Kind::Rx, kQuarterTurn);
        variable(joint, 0);
        constant(Kind::Rx, -kQuarterTurn);
        constant(Kind::Rz, -kQuarterTurn);
        constant(Kind::Rx, kQuarterTurn);
    }
    // Rotation about a unit axis u: M·Rz(θ)·Mᵀ with M = Rz(p)·Rx(q) taking z to u
    // (M·z = (sp·sq, -cp·sq, cq)).
    void variableAxis(int joint, const Eigen::Vector3d &u)
    {
        const double q = std::atan2(std::hypot(u.x(), u.y()), u.z());
        const double p = std::hypot(u.x(), u.y()) > 0.0 ? std::atan2(u.x(), -u.y()) : 0.0;
        constant(Kind::Rz, p);
        constant(Kind::Rx, q);
        variable(joint, 0);
        constant(Kind::Rx, -q);
        constant(Kind::Rz, -p);
    }

    // Merges neighbours of the same kind (Rz with Rz, …) where the product stays one factor:
    // constants add, and a constant Rz folds into a variable one (θ = const + q) since rotations
    // about one axis commute; two variable Rz stay apart. Factors that cancel are dropped.
    std::vector<Primitive> simplified() const
    {
        std::vector<Primitive> out;
        out.reserve(m_items.size());
        for (const Primitive &p : m_items) {
            if (!out.empty() && out.back().kind == p.kind &&
                (out.back().source.isFixed() || p.source.isFixed())) {
                Primitive &last = out.back();
                last.value += p.value;
                if (!p.source.isFixed())
                    last.source = p.source;
                if (last.source.isFixed() && std::abs(last.value) < 1e-15)
                    out.pop_back();
                continue;
            }
            out.push_back(p);
        }
        return out;
    }

private:
    std::vector<Primitive> m_items;
};

} // namespace

std::optional<DhTable> DhTable::fromSkeletonChain(const Skeleton &skeleton, int endJoint,
                                                  int chainRoot, std::string *error)
{
    auto fail = [error](const std::string &message) {
        if (error)
            *error = message;
        return std::nullopt;
    };
    if (endJoint < 0 || endJoint >= skeleton.jointCount())
        return fail("DH table: end joint index " + std::to_string(endJoint) + " is out of range");
    if (chainRoot < -1 || chainRoot >= skeleton.jointCount())
        return fail("DH table: chain root index " + std::to_string(chainRoot) + " is out of range");
    DhTable table;
    table.chain = skeleton.chainTo(endJoint, chainRoot);
    if (table.chain.empty())
        return fail("DH table: joint '" + skeleton.names()[chainRoot] +
                    "' is not an ancestor of '" + skeleton.names()[endJoint] + "'");

    // L = T(offset)·R(rest)·R(pose) for every joint, as primitive factors.
    PrimitiveList list;
    for (int j : table.chain) {
        list.translation(skeleton.offsets()[j]);
        list.rotation(ballRotation(skeleton.restRotations()[j]));
        switch (skeleton.types()[j]) {
        case JointType::Ball:
            list.variable(j, 2);
            list.variableY(j);
            list.variableX(j);
            break;
        case JointType::Hinge:
            list.variableAxis(j, skeleton.axes()[j]);
            break;
        case JointType::Fixed:
            break;
        }
    }

    // Greedy packing into rows Rz(θ)·Tz(d)·Tx(a)·Rx(α): a factor goes into the current row if its
    // slot comes after the last filled one, otherwise it opens a new row. A variable Rz is always
    // a row's θ, so each row has at most one joint value.
    int slot = 4; // "row full": the first factor opens a row
    for (const Primitive &p : list.simplified()) {
        const int k = static_cast<int>(p.kind);
        if (k <= slot) {
            table.links.emplace_back();
            table.sources.emplace_back();
        }
        DhLink &link = table.links.back();
        switch (p.kind) {
        case Kind::Rz:
            link.theta = p.value;
            table.sources.back() = p.source;
            break;
        case Kind::Tz:
            link.d = p.value;
            break;
        case Kind::Tx:
            link.a = p.value;
            break;
        case Kind::Rx:
            link.alpha = p.value;
            break;
        }
        slot = k;
    }
    return table;
}

void DhTable::jointValues(std::span<const Eigen::Vector3d> angles, std::span<double> q) const
{
    for (std::size_t i = 0; i < links.size() && i < q.size(); ++i) {
        const DhLinkSource &s = sources[i];
        q[i] = s.isFixed() || s.joint >= static_cast<int>(angles.size()) ? 0.0
                                                                         : angles[s.joint][s.axis];
    }
}

std::vector<double> DhTable::jointValues(std::span<const Eigen::Vector3d> angles) const
{
    std::vector<double> q(links.size(), 0.0);
    jointValues(angles, q);
    return q;
}

} // namespace marionette
