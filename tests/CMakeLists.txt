find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per module (tests/<module>/*_test.cpp), so a module's tests build on their own.
function(pbr_test_suite name)
  cmake_parse_arguments(ARG "NEEDS_EXE" "" "DEPS;LABELS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE ${ARG_DEPS} GTest::gtest_main GTest::gmock pbr_warnings)
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${name} PRIVATE
    PBR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    PBR_BINARY_DIR="${CMAKE_BINARY_DIR}"
    PBR_TEST_ASSET_ROOT="${PBRENDER_ASSET_ROOT_NORMAL}"
    PBR_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
    PBRENDER_EXE="$<TARGET_FILE:pbrender>")
  if(ARG_NEEDS_EXE)  # runs the pbrender executable in subprocesses
    add_dependencies(test_${name} pbrender)
  endif()
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${name};${ARG_LABELS}"
               ENVIRONMENT "PBRENDER_ASSET_ROOT=${PBRENDER_ASSET_ROOT_NORMAL}")
endfunction()

pbr_test_suite(core    DEPS pbr_core)
# Tests read files back with OpenImageIO directly: an independent reader of what pbrender writes.
pbr_test_suite(image   DEPS pbr_image OpenImageIO::OpenImageIO ZLIB::ZLIB)
pbr_test_suite(compare DEPS pbr_compare pbr_cli OpenImageIO::OpenImageIO NEEDS_EXE)
pbr_test_suite(assets  DEPS pbr_assets)
pbr_test_suite(scene   DEPS pbr_scene)
pbr_test_suite(shading DEPS pbr_core glm::glm)
pbr_test_suite(environment DEPS pbr_environment)
pbr_test_suite(occlusion DEPS pbr_occlusion)
pbr_test_suite(anim    DEPS pbr_anim pbr_assets)
pbr_test_suite(render  DEPS pbr_render pbr_anim pbr_compare OpenImageIO::OpenImageIO LABELS gpu)
pbr_test_suite(cli     DEPS pbr_cli OpenImageIO::OpenImageIO LABELS gpu NEEDS_EXE)

# Fuzz targets' corpora replayed through their entry points (tests/fuzz, docs/fuzzing.md): ctest -L fuzz
add_subdirectory(fuzz)

# Golden-image regression (golden/cases.json, docs/golden-tests.md): ctest -L golden
add_subdirectory(golden)

# cmake --install into a DESTDIR, the man page and completions, the Debian package (CPack).
add_test(NAME install.destdir-man-completions-deb
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_BINARY_DIR}/install-test)
set_tests_properties(install.destdir-man-completions-deb PROPERTIES LABELS "install" TIMEOUT 300)

# The CI job example of docs/ci.md, run against two goldens of this repository.
add_test(NAME install.ci-example
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/ci_example_test.sh $<TARGET_FILE:pbrender> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/ci-example-test)
set_tests_properties(install.ci-example PROPERTIES LABELS "install;gpu" TIMEOUT 300
                     ENVIRONMENT "PBRENDER_ASSET_ROOT=${PBRENDER_ASSET_ROOT_NORMAL}")

# The benchmark suite's smoke run: one 64² render through bench/suite.py, which fails if the
# render or its --stats cannot be read. No timing is asserted (speed lives in bench/ only).
find_program(PYTHON3 python3 REQUIRED)
add_test(NAME bench.suite-smoke
         COMMAND ${PYTHON3} ${CMAKE_SOURCE_DIR}/bench/suite.py --smoke --exe $<TARGET_FILE:pbrender>)
set_tests_properties(bench.suite-smoke PROPERTIES LABELS "bench;gpu" TIMEOUT 120)
