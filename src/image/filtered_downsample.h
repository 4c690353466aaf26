// Resolves a supersampled image: an integer-factor downsample through a named reconstruction
// filter (OpenImageIO's resize), as offline renderers filter their pixel samples.
#pragma once

#include <string_view>

namespace pbr {

// `src` is srcWidth × srcHeight linear RGBA floats; `dst` receives (srcWidth / factor) ×
// (srcHeight / factor) of them. `filter` is an OIIO filter name ("blackman-harris", "mitchell",
// "box"), `filterWidth` its full width in destination pixels.
void filteredDownsample(const float* src, int srcWidth, int srcHeight, int factor, std::string_view filter,
                        float filterWidth, float* dst);

}  // namespace pbr
