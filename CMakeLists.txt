cmake_minimum_required(VERSION 3.25)
project(pbrender VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PBRENDER_WERROR "Treat compiler warnings as errors" ON)
option(PBRENDER_TESTS "Build the test suite" ON)
# Unity build: each target's sources compile in batches of 8, so the heavy headers (Vulkan-Hpp,
# CLI11, nlohmann-json, GoogleTest) are parsed and instantiated once per batch: a clean build takes
# about a third of the CPU time (docs/build.md). OFF gives the quickest one-file rebuilds.
option(PBRENDER_UNITY_BUILD "Compile each target's sources in unity batches" ON)
if(PBRENDER_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()
option(PBRENDER_FUZZ "Build the libFuzzer targets (clang only; tools/fuzz.sh, docs/fuzzing.md)" OFF)
set(PBRENDER_ASSET_ROOT "${CMAKE_SOURCE_DIR}/../shared/assets" CACHE PATH
    "Default root of the shared third-party test assets (models/, environments/, references/)")
cmake_path(NORMAL_PATH PBRENDER_ASSET_ROOT OUTPUT_VARIABLE PBRENDER_ASSET_ROOT_NORMAL)

find_package(Vulkan REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(draco REQUIRED)  # KHR_draco_mesh_compression (Debian libdraco-dev)
find_package(meshoptimizer REQUIRED)  # EXT_meshopt_compression (Debian libmeshoptimizer-dev)
find_package(assimp REQUIRED)  # OBJ, FBX, PLY, STL, DAE models (Debian libassimp-dev)
find_package(OpenImageIO REQUIRED)
find_package(embree 3 REQUIRED)  # baked ambient occlusion (Debian libembree-dev)
# Debian 12's OpenImageIO config lists /usr/include/opencv4 although OIIO's headers never need it;
# drop it rather than install OpenCV.
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _oiio_inc EXCLUDE REGEX "opencv4")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_inc}")
find_package(PNG REQUIRED)  # also finds ZLIB (its CRC is used by tests)
find_package(JPEG REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
find_path(XXHASH_INCLUDE_DIR xxhash.h REQUIRED)  # used header-only (XXH_INLINE_ALL)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# Warnings for our own code only (third-party headers are included as SYSTEM).
add_library(pbr_warnings INTERFACE)
target_compile_options(pbr_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                       -Wno-missing-field-initializers
                       -Wno-restrict  # GCC 12 false positives in std::string operator+ (GCC PR 105329)
                       $<$<BOOL:${PBRENDER_WERROR}>:-Werror>)

# The fuzz build instruments everything for libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer;
# only tests/fuzz's targets are built in it (the normal test suite is not).
if(PBRENDER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PBRENDER_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Shaders.cmake)
include(cmake/Modules.cmake)

configure_file(src/core/version.cpp.in ${CMAKE_BINARY_DIR}/generated/version.cpp @ONLY)
# The git commit and build type, refreshed at every build (pbrender --version, image metadata).
set(_build_info ${CMAKE_BINARY_DIR}/generated/build_info.cpp)
set(_build_info_cmd ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${_build_info}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${CMAKE_SOURCE_DIR}/cmake/BuildInfo.cmake)
execute_process(COMMAND ${_build_info_cmd})
add_custom_target(pbr_build_info COMMAND ${_build_info_cmd} BYPRODUCTS ${_build_info} VERBATIM)

# Modules, dependencies one way (see docs/architecture.md).
pbr_module(core   DEPS Threads::Threads nlohmann_json::nlohmann_json PkgConfig::NETTLE
           EXTRA_SOURCES ${CMAKE_BINARY_DIR}/generated/version.cpp ${_build_info})
add_dependencies(pbr_core pbr_build_info)
target_link_libraries(pbr_core PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(pbr_core PRIVATE PBRENDER_PLUGIN_BUILD_DIR="${CMAKE_BINARY_DIR}")
# PNG/JPEG/EXR/HDR are read and written directly; OpenImageIO only through its dlopen'ed module
# (src/image/oiio_plugin.h), so that the executable does not load it at start-up.
pbr_module(image  DEPS pbr_core PNG::PNG JPEG::JPEG OpenEXR::OpenEXR)
add_library(pbrender_oiio MODULE src/plugins/oiio_plugin.cpp)
set_target_properties(pbrender_oiio PROPERTIES PREFIX "" OUTPUT_NAME pbrender-oiio
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)
target_include_directories(pbrender_oiio PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(pbrender_oiio PRIVATE OpenImageIO::OpenImageIO pbr_warnings)
add_dependencies(pbr_image pbrender_oiio)  # whatever links the image module can load it
pbr_module(compare DEPS pbr_image nlohmann_json::nlohmann_json)
pbr_module(assets DEPS pbr_image TinyGLTF::TinyGLTF draco::draco meshoptimizer::meshoptimizer assimp::assimp glm::glm
           nlohmann_json::nlohmann_json)
target_include_directories(pbr_assets PRIVATE ${XXHASH_INCLUDE_DIR})
pbr_module(scene  DEPS pbr_assets nlohmann_json::nlohmann_json)
pbr_module(environment DEPS pbr_scene pbr_image)
target_include_directories(pbr_environment PRIVATE ${XXHASH_INCLUDE_DIR})
pbr_module(anim   DEPS pbr_scene)
pbr_module(gpu    DEPS pbr_core Vulkan::Vulkan)
# Embree likewise, in pbrender-embree.so (src/occlusion/embree_plugin.h): only AO bakes load it.
pbr_module(occlusion DEPS pbr_scene)
add_library(pbrender_embree MODULE src/plugins/embree_plugin.cpp)
set_target_properties(pbrender_embree PROPERTIES PREFIX "" OUTPUT_NAME pbrender-embree
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)
target_include_directories(pbrender_embree PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(pbrender_embree PRIVATE embree glm::glm pbr_warnings)
add_dependencies(pbr_occlusion pbrender_embree)
pbr_module(render DEPS pbr_gpu pbr_scene pbr_environment pbr_occlusion pbr_shaders)
target_compile_definitions(pbr_scene PUBLIC
  PBRENDER_DEFAULT_ASSET_ROOT="${PBRENDER_ASSET_ROOT_NORMAL}")

# Subcommands live in a library (src/cli/*_command.cpp) so tests can drive them; main.cpp is thin.
pbr_module(cli    DEPS pbr_render pbr_compare pbr_anim CLI11::CLI11)
add_executable(pbrender src/main.cpp)
target_link_libraries(pbrender PRIVATE pbr_cli pbr_warnings)

include(cmake/Install.cmake)

if(PBRENDER_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(PBRENDER_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
