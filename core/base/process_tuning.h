// Two settings of the C libraries that must be in place when the program starts, so the
// program is started again, once, with them added to its environment.
//
// Transparent huge pages (the glibc tunable glibc.malloc.hugetlb=1: malloc asks the kernel to
// back its heap with 2 MiB pages). The skin weights of a large mesh touch a lot of fresh memory
// (the Laplacian, the factor, the per-vertex results), and on this project's CI machine, a
// virtual machine, every 4 KiB page fault costs about 5 us: filling 200 MB of new memory took
// 980 ms with 4 KiB pages and 23 ms with huge pages.
//
// One OpenMP thread (OMP_THREAD_LIMIT=1). CHOLMOD, which factors the weights' heat system,
// opens an OpenMP region of 4 threads for each block it assembles; on 2 cores the threads'
// wake-ups and waits cost more than they save: the factor of the makehuman body subdivided
// twice took 1.18 s of CPU with them and 0.87 s without.
#pragma once

namespace rs {

// Re-runs the program (/proc/self/exe, the same arguments) with the settings above added to
// the environment, unless the user set them already or this was done (RIGSTUDIO_TUNED is set
// and not empty; RIGSTUDIO_TUNED=0 switches it off). Returns only when it does nothing.
void restart_tuned(char** argv);

}  // namespace rs
