// A x = b for the bone heat system (core/skin/heat_weights.cpp): A symmetric positive definite,
// factored once as P A P^T = L L^T, then solved for many right-hand sides that are each nonzero
// on few rows, visiting only what they reach.
//
// The factor. CHOLMOD (SuiteSparse) orders the matrix by approximate minimum degree (on the
// makehuman body subdivided twice it fills 3% less than METIS's nested dissection, in a fifth of
// the time) and factors it supernodally: columns with the same pattern below the diagonal form
// one dense block, factored through BLAS. On a surface of 321,000 vertices that is several
// times faster than a column-by-column factorisation. The ordering needs only the pattern, so
// it is computed first (analyze), while the values are not known yet; factor then fills in the
// numbers. The blocks are stored column-major, so each column of L below its diagonal is one
// contiguous run of rows and values: the local solves walk them in place.
//
// The local solves exploit that a bone's heat is local: its right-hand side is nonzero only
// where the bone is the source, so the forward solve visits only the elimination-tree
// ancestors of those rows (Gilbert and Peierls), and the backward solve, which walks the
// elimination tree from its roots down, skips any subtree that holds no source and whose
// boundary values (the column of L above it) are all below `skip`: by the maximum principle of
// the M-matrix the whole subtree is below `skip` too.
#pragma once
#include <Eigen/SparseCore>

#include <memory>
#include <span>
#include <utility>
#include <vector>

namespace rs {

class LocalSolver {
public:
    struct Workspace {
        std::vector<double> y, x;
        std::vector<char> reached;
        std::vector<int> reach, visited, stack;
    };

    LocalSolver();
    ~LocalSolver();

    // The ordering and symbolic factor of a symmetric matrix given by its lower triangle (the
    // values are not read). False on failure.
    bool analyze(const Eigen::SparseMatrix<double>& lower);
    // The numeric factor of a matrix with the analyzed pattern. False when it fails or the
    // matrix is not positive definite.
    bool factor(const Eigen::SparseMatrix<double>& lower);
    Workspace workspace() const;

    // Solves with b[support[i]] = values[i] (system indices), appending (row, x_row) for
    // every x_row > keep to `out`; subtrees whose boundary is below `skip` stay 0.
    void solve(std::span<const int> support, std::span<const double> values, Workspace& ws,
               std::vector<std::pair<int, float>>& out, double skip, double keep) const;

private:
    struct Cholmod;
    std::unique_ptr<Cholmod> cholmod_;
    // Column k of L: its diagonal at x_[diag_[k]], then below_[k] entries, whose rows follow
    // the diagonal's row at rows_[k] in the supernode's row list.
    const double* x_ = nullptr;
    const int* s_ = nullptr;
    std::vector<size_t> diag_, rows_;
    std::vector<int> below_;
    std::vector<int> perm_, iperm_, parent_, child_start_, children_;
    int n_ = 0;
};

}  // namespace rs
