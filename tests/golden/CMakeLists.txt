# Golden-image regression tests (docs/golden-tests.md). One ctest per entry of golden/cases.json,
# named golden.CASE and labelled "golden": tools/golden-case.sh renders the case under validation
# and compares it with golden/CASE.exr (or .png) under the case's tolerance. A failure leaves
# candidate, diff map and an HTML report in <build>/golden-results/CASE/ and prints the path.
# Exit code 77 = skipped (shared assets missing).
include(${CMAKE_CURRENT_SOURCE_DIR}/cases.cmake)
set(_cases_file ${CMAKE_SOURCE_DIR}/golden/cases.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_cases_file})
pbr_golden_case_names(${_cases_file} _golden_cases)

set(_runner ${CMAKE_SOURCE_DIR}/tools/golden-case.sh)
set(_results ${CMAKE_BINARY_DIR}/golden-results)
set(_env "PBRENDER_ASSET_ROOT=${PBRENDER_ASSET_ROOT_NORMAL}")

foreach(_case IN LISTS _golden_cases)
  add_test(NAME golden.${_case}
           COMMAND ${_runner} --pbrender $<TARGET_FILE:pbrender> --results ${_results} ${_case})
  set_tests_properties(golden.${_case} PROPERTIES LABELS "golden;gpu" SKIP_RETURN_CODE 77
                       ENVIRONMENT "${_env}" TIMEOUT 300)
endforeach()

# Determinism: the same case rendered twice on this machine must be bit-identical, with the same
# and with a different lavapipe thread count. determinism.sh CASE THREADS_A THREADS_B.
foreach(_spec "default;2;2" "default;1;2" "scene-lights;1;2" "scene-damaged-helmet;2;2")
  list(GET _spec 0 _case)
  list(GET _spec 1 _a)
  list(GET _spec 2 _b)
  set(_name golden-determinism.${_case}.threads-${_a}-vs-${_b})
  add_test(NAME ${_name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:pbrender>
                   ${CMAKE_BINARY_DIR}/golden-determinism/${_case}-${_a}-${_b} ${_case} ${_a} ${_b})
  set_tests_properties(${_name} PROPERTIES LABELS "golden;gpu" SKIP_RETURN_CODE 77
                       ENVIRONMENT "${_env}" TIMEOUT 300)
endforeach()

# The manifest records each golden's SHA-256, tolerance, size, arguments and device (lavapipe).
add_test(NAME golden-manifest.matches-goldens
         COMMAND ${CMAKE_COMMAND} -DCASES=${_cases_file} -DMANIFEST=${CMAKE_SOURCE_DIR}/golden/manifest.json
                 -DGOLDEN_DIR=${CMAKE_SOURCE_DIR}/golden -P ${CMAKE_CURRENT_SOURCE_DIR}/manifest_check.cmake)
set_tests_properties(golden-manifest.matches-goldens PROPERTIES LABELS "golden")

# The suite can fail: a case checked against another case's golden must fail, with a report.
add_test(NAME golden-selftest.mismatch-fails-with-report
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/selftest.sh $<TARGET_FILE:pbrender>
                 ${CMAKE_BINARY_DIR}/golden-selftest)
set_tests_properties(golden-selftest.mismatch-fails-with-report PROPERTIES LABELS "golden;gpu"
                     ENVIRONMENT "${_env}" TIMEOUT 300)
