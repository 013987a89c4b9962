// Transparent huge pages for the whole process, through glibc's own switch: the tunable
// glibc.malloc.hugetlb=1 makes malloc advise the kernel to back its heap with 2 MiB pages.
//
// Why: the skin weights of a large mesh touch a lot of fresh memory (the Laplacian, the
// factor, the per-vertex results: over 1 GB in all for 321,000 vertices), and on this project's
// CI machine, a virtual machine, every 4 KiB page fault costs about 5 µs: filling 200 MB of new
// memory took 980 ms with 4 KiB pages and 23 ms with huge pages. glibc reads its tunables only
// when a program starts, so the program is started again, once, with the tunable added.
#pragma once

namespace rs {

// Re-runs the program (/proc/self/exe, the same arguments) with glibc.malloc.hugetlb=1 added
// to GLIBC_TUNABLES, when the kernel offers huge pages on request ("madvise" in
// /sys/kernel/mm/transparent_hugepage/enabled) and this was not done yet. Returns only when it
// does nothing (set RIGSTUDIO_HUGE_PAGES=0 to switch it off).
void restart_with_huge_pages(char** argv);

}  // namespace rs
