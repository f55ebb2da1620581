// Eigen's SimplicialLDLT (AMD ordering) rather than CHOLMOD: both were measured on the bone-heat
// system of the 104k-vertex mannequin (BM_HeatWeights/100000, this 2-core machine, Debian's
// reference BLAS): factorisation 0.36 s of CPU with SimplicialLDLT against 0.40–0.44 s with
// CHOLMOD's supernodal factorisation (its default orderings), and per-joint solves as fast or
// faster (CHOLMOD also needs a cholmod_common per solving thread). With no gain, the header-only
// Eigen keeps the build free of another library.
#include "boneheatsolver.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <QCoreApplication>

namespace marionette {

struct BoneHeatSolver::Factor
{
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt;
};

BoneHeatSolver::BoneHeatSolver() = default;
BoneHeatSolver::~BoneHeatSolver() = default;

QString BoneHeatSolver::backendName()
{
    return QStringLiteral("Eigen SimplicialLDLT");
}

bool BoneHeatSolver::factorise(int n, const Entries &lower, QString *error)
{
    m_factor = std::make_unique<Factor>();
    m_size = n;
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(lower.values.size());
    for (size_t i = 0; i < lower.values.size(); ++i)
        triplets.emplace_back(lower.rows[i], lower.columns[i], lower.values[i]);
    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(triplets.begin(), triplets.end());
    triplets = {};
    m_factor->ldlt.compute(a);
    if (m_factor->ldlt.info() != Eigen::Success) {
        if (error)
            *error = QCoreApplication::translate(
                "AutoWeights", "The heat equation of this mesh cannot be solved (its matrix is "
                               "not positive definite).");
        m_factor.reset();
        return false;
    }
    return true;
}

void BoneHeatSolver::solve(std::span<const double> b, std::span<double> x) const
{
    // SimplicialLDLT::solve() only reads the factor: threads may solve at once.
    const Eigen::Map<const Eigen::VectorXd> rhs(b.data(), m_size);
    Eigen::Map<Eigen::VectorXd> out(x.data(), m_size);
    out = m_factor->ldlt.solve(rhs);
}

} // namespace marionette
