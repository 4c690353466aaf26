// Transparent huge pages for the large buffers of a render. A 512² DamagedHelmet touches ~400 MB
// once each (decoded textures, mip chains, staging and — on a CPU Vulkan driver — device memory);
// with 4 KiB pages that is ~90 000 page faults, about 30 % of the whole run on a virtual machine.
// glibc backs its large chunks with huge pages when its tunable glibc.malloc.hugetlb=1 is set,
// which is read only when a process starts: so a render re-executes itself once with it set
// (3× fewer faults, measured in bench/README.md).
#pragma once

namespace pbr {

// Re-executes /proc/self/exe with GLIBC_TUNABLES extended by glibc.malloc.hugetlb=1, for commands
// that allocate large buffers (render, compare). Returns, doing nothing, when the tunable is
// already set, PBRENDER_HUGE_PAGES=0, the kernel's transparent huge pages are off, exec fails, or
// the build uses AddressSanitizer (its allocator replaces glibc's).
void reexecWithHugePages(int argc, char** argv);

}  // namespace pbr
