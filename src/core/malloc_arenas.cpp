#include "core/malloc_arenas.h"

#include <cstdlib>
#include <string_view>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace pbr {

void useOneMallocArena() {
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
    if (const char* opt = std::getenv("PBRENDER_MALLOC_ARENAS");
        opt && std::string_view(opt) == "0")
        return;
    mallopt(M_ARENA_MAX, 1);
#endif
}

}  // namespace pbr
