// One malloc arena for the whole process. glibc gives every thread that allocates its own arena
// (up to 8 per core), and memory freed into a thread's arena is kept for that arena: the decode,
// mip and llvmpipe threads of a 512² DamagedHelmet render left ~50 MB of freed memory resident
// (peak RSS 329 → 282 MB with one arena, no slower: bench/README.md). pbrender's threads allocate
// few small blocks; its large buffers are mapped and unmapped outside the arenas.
#pragma once

namespace pbr {

// Limits glibc to one arena (mallopt M_ARENA_MAX); call first in main, before any thread starts.
// Does nothing when PBRENDER_MALLOC_ARENAS=0, with AddressSanitizer (its allocator replaces
// glibc's) or outside glibc.
void useOneMallocArena();

}  // namespace pbr
