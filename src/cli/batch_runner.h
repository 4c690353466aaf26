// `pbrender render`: every scene given, every selected frame of each, through one Renderer (one
// device, pipelines, uploads and IBL for the whole call). A still is a batch of one frame.
#pragma once

#include "cli/render_options.h"

namespace pbr::cli {

// Returns the exit code; throws InputError/RenderError like every command (app.cpp maps them).
int runBatch(const RenderArgs& args);

}  // namespace pbr::cli
