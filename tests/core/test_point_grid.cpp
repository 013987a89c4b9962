// PointGrid (core/geom/point_grid.h) against brute force (near and any_near), and the two uses built on it:
// mirror images (core/skin/mirror_weights.h) and the factor's local solves.
#include "core/geom/point_grid.h"
#include "core/skin/local_solver.h"
#include "core/skin/mirror_weights.h"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <random>

using namespace rs;

namespace {

// Points in clusters (so many lie within any tolerance of each other) plus exact duplicates.
std::vector<glm::vec3> clustered_points(size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), small(-1e-3f, 1e-3f);
    std::vector<glm::vec3> p;
    while (p.size() < n) {
        const glm::vec3 c(u(rng), u(rng), u(rng));
        for (int k = 0; k < 5 && p.size() < n; ++k) p.push_back(c + glm::vec3(small(rng), small(rng), small(rng)));
        if (p.size() < n) p.push_back(p.back());
    }
    return p;
}

std::vector<uint32_t> brute_near(const std::vector<glm::vec3>& p, const glm::vec3& q, float tol) {
    std::vector<uint32_t> out;
    for (uint32_t i = 0; i < p.size(); ++i)
        if (glm::length(p[i] - q) <= tol) out.push_back(i);
    return out;
}

}  // namespace

TEST(PointGrid, FindsExactlyThePointsWithinTheTolerance) {
    const std::vector<glm::vec3> p = clustered_points(3000, 7);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.1f, 1.1f);
    for (float tol : {0.0f, 1e-4f, 1e-3f, 2e-3f, 0.05f, 0.3f}) {
        const PointGrid grid(p, tol);
        size_t found = 0;
        for (int q = 0; q < 400; ++q) {
            // Half the queries on points (so matches exist), half anywhere.
            const glm::vec3 at = q % 2 ? p[size_t(q) * 7 % p.size()] : glm::vec3(u(rng), u(rng), u(rng));
            std::vector<uint32_t> got;
            grid.near(at, [&](uint32_t i) { got.push_back(i); });
            std::sort(got.begin(), got.end());
            EXPECT_EQ(got, brute_near(p, at, tol)) << "tolerance " << tol << " query " << q;
            EXPECT_EQ(grid.any_near(at), !got.empty()) << "tolerance " << tol << " query " << q;
            found += got.size();
        }
        EXPECT_GT(found, 200u) << "tolerance " << tol;  // the on-point queries find at least themselves
    }
}

TEST(PointGrid, MirrorImagesMatchBruteForce) {
    std::vector<glm::vec3> p = clustered_points(1000, 11);
    const size_t half = p.size();
    for (size_t i = 0; i < half; ++i) p.emplace_back(-p[i].x + 1e-6f, p[i].y, p[i].z);  // images, slightly off
    const float tol = 1e-4f;
    const std::vector<int> m = mirror_points(p, tol);
    size_t matched = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        const glm::vec3 image(-p[i].x, p[i].y, p[i].z);
        float best = tol;
        int expect = -1;
        for (size_t j = 0; j < p.size(); ++j) {
            const float d = glm::length(p[j] - image);
            if (d < best || (d == best && (expect < 0 || int(j) < expect))) best = d, expect = int(j);
        }
        EXPECT_EQ(m[i], expect) << "point " << i;
        matched += m[i] >= 0;
    }
    EXPECT_EQ(matched, p.size());  // every point and every image has its partner
}

TEST(PointGrid, NoPointsAndNonFiniteQueriesFindNothing) {
    const std::vector<glm::vec3> none;
    const PointGrid empty(none, 0.1f);
    int calls = 0;
    empty.near(glm::vec3(0.0f), [&](uint32_t) { ++calls; });
    const std::vector<glm::vec3> one{glm::vec3(1.0f, 2.0f, 3.0f)};
    const PointGrid grid(one, 0.1f);
    grid.near(glm::vec3(NAN), [&](uint32_t) { ++calls; });
    grid.near(glm::vec3(1e30f), [&](uint32_t) { ++calls; });
    EXPECT_EQ(calls, 0);
    grid.near(glm::vec3(1.05f, 2.0f, 3.0f), [&](uint32_t) { ++calls; });
    EXPECT_EQ(calls, 1);
}

// The supernodal factor walked in place solves like a direct solve, for a right-hand side on a
// few rows: a path graph's Laplacian plus a diagonal (an M-matrix, as the heat system is).
TEST(LocalSolver, SolvesLikeADirectFactorisation) {
    const int n = 400;
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < n; ++i) {
        t.emplace_back(i, i, 2.0 + (i % 7 == 0 ? 0.5 : 0.01));
        if (i + 1 < n) t.emplace_back(i + 1, i, -1.0), t.emplace_back(i, i + 1, -1.0);
        if (i + 20 < n) t.emplace_back(i + 20, i, -0.3), t.emplace_back(i, i + 20, -0.3), t.emplace_back(i, i, 0.3), t.emplace_back(i + 20, i + 20, 0.3);
    }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    const Eigen::SparseMatrix<double> lower = A.triangularView<Eigen::Lower>();
    LocalSolver solver;
    ASSERT_TRUE(solver.analyze(lower));
    ASSERT_TRUE(solver.factor(lower));
    const std::vector<int> support{3, 150, 151};
    const std::vector<double> values{1.0, 0.5, 2.0};
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
    for (size_t i = 0; i < support.size(); ++i) b[support[i]] = values[i];
    const Eigen::VectorXd expect = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>(A).solve(b);
    LocalSolver::Workspace ws = solver.workspace();
    std::vector<std::pair<int, float>> x;
    solver.solve(support, values, ws, x, 0.0, 0.0);  // nothing skipped, everything kept
    Eigen::VectorXd got = Eigen::VectorXd::Zero(n);
    for (auto [row, value] : x) got[row] = value;
    EXPECT_LT((got - expect).cwiseAbs().maxCoeff(), 1e-6 * expect.cwiseAbs().maxCoeff());
    EXPECT_GT(x.size(), 100u);
    // Not positive definite: refused.
    Eigen::SparseMatrix<double> bad = lower;
    bad.coeffRef(10, 10) = -1.0;
    LocalSolver refused;
    ASSERT_TRUE(refused.analyze(bad));
    EXPECT_FALSE(refused.factor(bad));
}
