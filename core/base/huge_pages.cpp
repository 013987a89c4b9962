#include "core/base/huge_pages.h"

#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace rs {

void restart_with_huge_pages(char** argv) {
    if (std::getenv("RIGSTUDIO_HUGE_PAGES")) return;  // done already, or switched off
    std::string mode;
    std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), mode);
    if (mode.find("[madvise]") == std::string::npos) return;  // "always": nothing to ask; "never": nothing to get
    const char* old = std::getenv("GLIBC_TUNABLES");
    const std::string before = old ? old : "";
    std::string tunables = before;
    if (tunables.find("glibc.malloc.hugetlb") != std::string::npos) return;  // the user chose
    tunables += (tunables.empty() ? "" : ":") + std::string("glibc.malloc.hugetlb=1");
    setenv("GLIBC_TUNABLES", tunables.c_str(), 1);
    setenv("RIGSTUDIO_HUGE_PAGES", "1", 1);
    execv("/proc/self/exe", argv);  // returns only on failure: then run as we are
    if (old) setenv("GLIBC_TUNABLES", before.c_str(), 1);
    else unsetenv("GLIBC_TUNABLES");
    unsetenv("RIGSTUDIO_HUGE_PAGES");
}

}  // namespace rs
