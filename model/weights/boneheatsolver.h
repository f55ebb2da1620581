#pragma once

#include <QString>

#include <memory>
#include <span>
#include <vector>

namespace marionette {

/// The sparse factorisation behind bone heat: factorise a symmetric positive definite matrix
/// once, then solve for many right-hand sides, from several threads at once.
class BoneHeatSolver
{
public:
    /// Lower triangle of an n × n matrix as (row, column, value) entries with row >= column;
    /// repeated entries add up.
    struct Entries
    {
        std::vector<int> rows;
        std::vector<int> columns;
        std::vector<double> values;
    };

    BoneHeatSolver();
    ~BoneHeatSolver();
    BoneHeatSolver(const BoneHeatSolver &) = delete;
    BoneHeatSolver &operator=(const BoneHeatSolver &) = delete;

    /// Factorises the matrix; false with a translated message when it is not positive definite.
    bool factorise(int n, const Entries &lower, QString *error);
    /// x = A⁻¹ b (both of size n). Thread-safe once factorise() succeeded.
    void solve(std::span<const double> b, std::span<double> x) const;
    int size() const { return m_size; }
    /// The library doing the work ("CHOLMOD" or "Eigen SimplicialLDLT"), for reports.
    static QString backendName();

private:
    struct Factor;
    std::unique_ptr<Factor> m_factor;
    int m_size = 0;
};

} // namespace marionette
