// One malloc arena for the whole process. glibc gives every thread that allocates its own arena
// (up to 8 per core); memory freed into a thread's arena stays there, and those arenas' heaps get
// no huge pages (core/huge_pages.h). A 512² DamagedHelmet render with one arena: peak RSS 329 →
// 282 MB, page faults 23 900 → 5 300, CPU time −20 % (bench/README.md). pbrender's threads
// allocate few small blocks, so the shared arena's lock is not contended.
#pragma once

namespace pbr {

// Limits glibc to one arena (mallopt M_ARENA_MAX); call first in main, before any thread starts.
// Does nothing when PBRENDER_MALLOC_ARENAS=0, with AddressSanitizer (its allocator replaces
// glibc's) or outside glibc.
void useOneMallocArena();

}  // namespace pbr
