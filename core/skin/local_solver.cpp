#include "core/skin/local_solver.h"

#include <cholmod.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rs {

// CHOLMOD's workspace and the factor, released together.
struct LocalSolver::Cholmod {
    cholmod_common c;
    cholmod_factor* L = nullptr;
    Cholmod() {
        cholmod_start(&c);
        c.print = 0;  // errors come back as a status, never printed
        c.supernodal = CHOLMOD_SUPERNODAL;
        c.nmethods = 1;
        c.method[0].ordering = CHOLMOD_AMD;
        c.quick_return_if_not_posdef = true;
        // Supernodes amalgamated twice as far as CHOLMOD's default (4, 16, 48 columns): fewer,
        // larger BLAS calls; the factor of the makehuman body subdivided once took 127 ms of
        // CPU with the default and 95 ms so, subdivided twice 860 and 700 ms. The local solves
        // walk the padding zeros too, which costs them less than that on 2 threads.
        for (size_t& n : c.nrelax) n *= 2;
    }
    ~Cholmod() {
        if (L) cholmod_free_factor(&L, &c);
        cholmod_finish(&c);
    }
};

namespace {

// A column-major Eigen matrix's lower triangle seen as CHOLMOD's compressed columns.
cholmod_sparse view(const Eigen::SparseMatrix<double>& A) {
    cholmod_sparse a{};
    a.nrow = size_t(A.rows()), a.ncol = size_t(A.cols());
    a.nzmax = size_t(A.nonZeros());
    a.p = const_cast<int*>(A.outerIndexPtr());
    a.i = const_cast<int*>(A.innerIndexPtr());
    a.nz = const_cast<int*>(A.innerNonZeroPtr());
    a.x = const_cast<double*>(A.valuePtr());
    a.stype = -1;
    a.itype = CHOLMOD_INT, a.xtype = CHOLMOD_REAL, a.dtype = CHOLMOD_DOUBLE;
    a.sorted = 1;
    a.packed = A.isCompressed();
    return a;
}

}  // namespace

LocalSolver::LocalSolver() = default;
LocalSolver::~LocalSolver() = default;

bool LocalSolver::analyze(const Eigen::SparseMatrix<double>& lower) {
    n_ = int(lower.rows());
    cholmod_ = std::make_unique<Cholmod>();
    cholmod_sparse a = view(lower);
    cholmod_->L = cholmod_analyze(&a, &cholmod_->c);
    return cholmod_->L && cholmod_->c.status == CHOLMOD_OK && cholmod_->L->is_super;
}

bool LocalSolver::factor(const Eigen::SparseMatrix<double>& lower) {
    if (!cholmod_ || !cholmod_->L || int(lower.rows()) != n_) return false;
    cholmod_sparse a = view(lower);
    cholmod_common& c = cholmod_->c;
    const cholmod_factor& L = *cholmod_->L;
    if (!cholmod_factorize(&a, cholmod_->L, &c) || c.status != CHOLMOD_OK || L.minor < size_t(n_) || !L.is_super) return false;
    const int *super = static_cast<const int*>(L.super), *pi = static_cast<const int*>(L.pi), *px = static_cast<const int*>(L.px);
    x_ = static_cast<const double*>(L.x), s_ = static_cast<const int*>(L.s);
    diag_.resize(size_t(n_)), rows_.resize(size_t(n_)), below_.resize(size_t(n_));
    parent_.assign(size_t(n_), -1);
    for (size_t sn = 0; sn < L.nsuper; ++sn) {
        const int rows = pi[sn + 1] - pi[sn];
        for (int k = super[sn]; k < super[sn + 1]; ++k) {
            const int col = k - super[sn];
            diag_[size_t(k)] = size_t(px[sn]) + size_t(col) * size_t(rows) + size_t(col);
            rows_[size_t(k)] = size_t(pi[sn] + col);
            below_[size_t(k)] = rows - col - 1;
            const double d = x_[diag_[size_t(k)]];
            if (!(d > 0.0) || !std::isfinite(d)) return false;
            // The elimination-tree parent: the first row below the diagonal.
            for (int e = 1; e <= below_[size_t(k)]; ++e) {
                const int r = s_[rows_[size_t(k)] + size_t(e)];
                if (!std::isfinite(x_[diag_[size_t(k)] + size_t(e)])) return false;
                if (parent_[size_t(k)] < 0 || r < parent_[size_t(k)]) parent_[size_t(k)] = r;
            }
        }
    }
    // CHOLMOD's Perm[k] is the row of A that is pivot k.
    const int* perm = static_cast<const int*>(L.Perm);
    perm_.resize(size_t(n_)), iperm_.resize(size_t(n_));
    for (int k = 0; k < n_; ++k) iperm_[size_t(k)] = perm[k], perm_[size_t(perm[k])] = k;
    // Children of each column in CSR form; the roots are the children of n_.
    child_start_.assign(size_t(n_) + 2, 0);
    auto up = [&](int j) { return size_t(parent_[size_t(j)] < 0 ? n_ : parent_[size_t(j)]); };
    for (int j = 0; j < n_; ++j) ++child_start_[up(j) + 1];
    std::partial_sum(child_start_.begin(), child_start_.end(), child_start_.begin());
    children_.resize(size_t(n_));
    std::vector<int> fill(child_start_.begin(), child_start_.end() - 1);
    for (int j = 0; j < n_; ++j) children_[size_t(fill[up(j)]++)] = j;
    return true;
}

LocalSolver::Workspace LocalSolver::workspace() const {
    Workspace ws;
    ws.y.assign(size_t(n_), 0.0), ws.x.assign(size_t(n_), 0.0), ws.reached.assign(size_t(n_), 0);
    return ws;
}

void LocalSolver::solve(std::span<const int> support, std::span<const double> values, Workspace& ws,
                        std::vector<std::pair<int, float>>& out, double skip, double keep) const {
    // Forward: L y = P b over the ancestors of the support, in increasing order.
    ws.reach.clear();
    for (size_t i = 0; i < support.size(); ++i) {
        int k = perm_[size_t(support[i])];
        ws.y[size_t(k)] += values[i];
        for (; k >= 0 && !ws.reached[size_t(k)]; k = parent_[size_t(k)]) ws.reached[size_t(k)] = 1, ws.reach.push_back(k);
    }
    std::sort(ws.reach.begin(), ws.reach.end());
    for (int k : ws.reach) {
        const double* lx = x_ + diag_[size_t(k)];
        const int* li = s_ + rows_[size_t(k)];
        const double yk = ws.y[size_t(k)] /= lx[0];
        if (yk != 0.0)
            for (int e = 1; e <= below_[size_t(k)]; ++e) ws.y[size_t(li[e])] -= lx[e] * yk;
    }
    // Backward: L^T x = y, top-down over the elimination tree from the roots the forward
    // solve reached; a subtree outside the reach whose boundary values are all < skip is
    // skipped (left 0).
    ws.visited.clear(), ws.stack.clear();
    for (int k : ws.reach)
        if (parent_[size_t(k)] < 0) ws.stack.push_back(k);
    while (!ws.stack.empty()) {
        const int k = ws.stack.back();
        ws.stack.pop_back();
        const double* lx = x_ + diag_[size_t(k)];
        const int* li = s_ + rows_[size_t(k)];
        double sum = 0.0, boundary = 0.0;
        for (int e = 1; e <= below_[size_t(k)]; ++e) {
            const double xr = ws.x[size_t(li[e])];
            sum += lx[e] * xr;
            boundary = std::max(boundary, std::abs(xr));
        }
        if (!ws.reached[size_t(k)] && boundary < skip) continue;
        ws.x[size_t(k)] = (ws.y[size_t(k)] - sum) / lx[0];
        ws.visited.push_back(k);
        for (int c = child_start_[size_t(k)]; c < child_start_[size_t(k) + 1]; ++c) ws.stack.push_back(children_[size_t(c)]);
    }
    for (int k : ws.visited) {
        if (ws.x[size_t(k)] > keep) out.emplace_back(iperm_[size_t(k)], float(ws.x[size_t(k)]));
        ws.x[size_t(k)] = 0.0;
    }
    for (int k : ws.reach) ws.y[size_t(k)] = 0.0, ws.reached[size_t(k)] = 0;
}

}  // namespace rs
