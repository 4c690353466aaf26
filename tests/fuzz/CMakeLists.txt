# Fuzz targets (docs/fuzzing.md, tools/fuzz.sh). With -DPBRENDER_FUZZ=ON (clang) each
# tests/fuzz/fuzz_NAME.cpp links with libFuzzer as fuzz_NAME; in the normal build it links with
# replay_main.cpp as fuzz_replay_NAME, and ctest replays the kept corpus through it (label fuzz).
set(_fuzz_deps
    scene   pbr_scene
    gltf    pbr_assets
    image   pbr_environment
    compare pbr_compare)
while(_fuzz_deps)
  list(POP_FRONT _fuzz_deps name dep)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(name STREQUAL "scene")
    list(APPEND corpus ${CMAKE_SOURCE_DIR}/scenes)  # the project's scenes are seeds too
  endif()
  if(PBRENDER_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp fuzz_support.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${name} PRIVATE ${dep} pbr_warnings)
  else()
    add_executable(fuzz_replay_${name} fuzz_${name}.cpp fuzz_support.cpp replay_main.cpp)
    target_link_libraries(fuzz_replay_${name} PRIVATE ${dep} pbr_warnings)
    add_test(NAME fuzz.replay-${name} COMMAND fuzz_replay_${name} ${corpus})
    set_tests_properties(fuzz.replay-${name} PROPERTIES LABELS "fuzz" TIMEOUT 60
                         ENVIRONMENT "PBRENDER_ASSET_ROOT=${PBRENDER_ASSET_ROOT_NORMAL}")
  endif()
endwhile()
