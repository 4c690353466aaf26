// pbrender's entry point: parses the command line and maps exceptions to exit codes.
#include "cli/app.h"
#include "core/huge_pages.h"
#include "core/interrupt.h"
#include "core/malloc_arenas.h"

int main(int argc, char** argv) {
    pbr::reexecWithHugePages(argc, argv);
    pbr::useOneMallocArena();
    pbr::installInterruptHandling();
    return pbr::cli::runApp(argc, argv);
}
