// The glTF writer of the asset tests, compiled into this binary too (see tests/render/).
#include "assets/gltf_builder.cpp"  // NOLINT(bugprone-suspicious-include)
