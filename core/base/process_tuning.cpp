#include "core/base/process_tuning.h"

#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace rs {

namespace {

// True when the kernel gives huge pages to memory that asks ("madvise"); with "always" every
// allocation gets them anyway, with "never" none does.
bool huge_pages_on_request() {
    std::string mode;
    std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), mode);
    return mode.find("[madvise]") != std::string::npos;
}

bool is_set(const char* name) {
    const char* v = std::getenv(name);
    return v && *v;
}

}  // namespace

void restart_tuned(char** argv) {
    if (is_set("RIGSTUDIO_TUNED")) return;  // done already, or switched off
    const char* old = std::getenv("GLIBC_TUNABLES");
    const std::string tunables = old ? old : "";
    const bool add_huge = huge_pages_on_request() && tunables.find("glibc.malloc.hugetlb") == std::string::npos;
    const bool add_omp = !is_set("OMP_THREAD_LIMIT");
    if (!add_huge && !add_omp) return;
    if (add_huge) setenv("GLIBC_TUNABLES", (tunables + (tunables.empty() ? "" : ":") + "glibc.malloc.hugetlb=1").c_str(), 1);
    if (add_omp) setenv("OMP_THREAD_LIMIT", "1", 1);
    setenv("RIGSTUDIO_TUNED", "1", 1);
    execv("/proc/self/exe", argv);  // returns only on failure: then run as we are
    if (add_huge && old) setenv("GLIBC_TUNABLES", tunables.c_str(), 1);
    if (add_huge && !old) unsetenv("GLIBC_TUNABLES");
    if (add_omp) unsetenv("OMP_THREAD_LIMIT");
    unsetenv("RIGSTUDIO_TUNED");
}

}  // namespace rs
