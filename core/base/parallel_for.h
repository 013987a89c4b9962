// Runs f(begin, end) over [0, n) split into `threads` contiguous ranges, one per thread (the
// calling thread takes the first), and waits for all. For loops whose iterations are
// independent and similar in cost (per-vertex work).
#pragma once
#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace rs {

template <class F>
void parallel_for(size_t n, int threads, F&& f) {
    const size_t parts = std::clamp<size_t>(size_t(std::max(threads, 1)), 1, std::max<size_t>(n, 1));
    std::vector<std::thread> pool;
    for (size_t p = 1; p < parts; ++p) pool.emplace_back([&, p] { f(n * p / parts, n * (p + 1) / parts); });
    f(0, n / parts);
    for (std::thread& t : pool) t.join();
}

}  // namespace rs
