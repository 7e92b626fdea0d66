# SPDX-License-Identifier: LGPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)

function(ponyx_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ponyx::lab GTest::gtest GTest::gtest_main mpfr gmp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE PONYX_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  target_compile_options(${name} PRIVATE ${PONYX_WARN_FLAGS})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

ponyx_test(test_random_reference validation test_random_reference.cpp)
ponyx_test(test_two_robot unit test_two_robot.cpp)
target_include_directories(test_two_robot PRIVATE ${PROJECT_SOURCE_DIR}/src ${MPFI_INCLUDE_DIR})  # Tangent_filter_off
# The fast path's proof called directly (internal header: MPFI, the frame).
ponyx_test(test_fast_path_internal validation test_fast_path_internal.cpp)
target_include_directories(test_fast_path_internal PRIVATE ${PROJECT_SOURCE_DIR}/src ${MPFI_INCLUDE_DIR})
target_link_libraries(test_fast_path_internal PRIVATE ${MPFI_LIBRARY})
# Double-double balls against MPFR (internal header).
ponyx_test(test_double_double unit test_double_double.cpp)
target_include_directories(test_double_double PRIVATE ${PROJECT_SOURCE_DIR}/src ${MPFI_INCLUDE_DIR})
target_link_libraries(test_double_double PRIVATE ${MPFI_LIBRARY})
ponyx_test(test_io unit test_io.cpp)
target_include_directories(test_io PRIVATE ${PROJECT_SOURCE_DIR}/src)
ponyx_test(test_torture torture test_torture.cpp)
ponyx_test(test_online unit test_online.cpp)
ponyx_test(test_point_sets unit test_point_sets.cpp)
ponyx_test(test_regions unit test_regions.cpp)
ponyx_test(test_obstacles unit test_obstacles.cpp)
target_include_directories(test_obstacles PRIVATE ${PROJECT_SOURCE_DIR}/src ${MPFI_INCLUDE_DIR})
ponyx_test(test_ratio unit test_ratio.cpp)
ponyx_test(test_relay_family unit test_relay_family.cpp)
ponyx_test(test_paper_claims validation test_paper_claims.cpp)
target_compile_definitions(test_paper_claims PRIVATE PONYX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

ponyx_test(test_cli unit test_cli.cpp)
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
if(PONYX_SANITIZE)
  target_compile_definitions(test_cli PRIVATE PONYX_UNDER_SANITIZER=1)
endif()
target_compile_definitions(test_cli PRIVATE
  PONYX_CLI="$<TARGET_FILE:ponyx_cli>"
  PONYX_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(test_cli ponyx_cli)

# ponyx serve over HTTP (cpp-httplib's client), against the command line.
ponyx_test(test_serve unit test_serve.cpp)
target_link_libraries(test_serve PRIVATE nlohmann_json::nlohmann_json PkgConfig::HTTPLIB)
target_compile_definitions(test_serve PRIVATE
  PONYX_CLI="$<TARGET_FILE:ponyx_cli>"
  PONYX_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(test_serve ponyx_cli)


# A consumer built without the sanitizer runtime cannot load a sanitized
# library: the packaging test runs in the normal build only.
if(NOT PONYX_SANITIZE)
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/consumer)
set_tests_properties(consumer_find_package PROPERTIES LABELS unit TIMEOUT 300)
endif()

ponyx_test(test_batch unit test_batch.cpp)
target_link_libraries(test_batch PRIVATE nlohmann_json::nlohmann_json)

ponyx_test(test_validate validation test_validate.cpp)
target_link_libraries(test_validate PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_validate PRIVATE PONYX_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")

find_package(tinyxml2 REQUIRED)
ponyx_test(test_svg unit test_svg.cpp)
target_link_libraries(test_svg PRIVATE tinyxml2::tinyxml2)
target_compile_definitions(test_svg PRIVATE PONYX_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")

ponyx_test(test_n_robot validation test_n_robot.cpp)
target_link_libraries(test_n_robot PRIVATE NLopt::nlopt)
target_include_directories(test_n_robot PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the chain filter

ponyx_test(test_graph_delivery unit test_graph_delivery.cpp)
target_include_directories(test_graph_delivery PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the reference engine
ponyx_test(test_graph_io unit test_graph_io.cpp)

ponyx_test(test_grid validation test_grid.cpp)

# The layer rule (docs/architecture.md) on the source tree, and on a small
# tree that breaks it (the check must name the upward includes).
add_test(NAME layering
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
add_test(NAME layering_rejects_upward_includes
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/layering/upward
          -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(layering layering_rejects_upward_includes PROPERTIES LABELS unit)
set_tests_properties(layering_rejects_upward_includes PROPERTIES PASS_REGULAR_EXPRESSION
  "number.hpp \\(layer core\\) includes a header of the higher layer solvers[^\n]*\n[^\n]*upward.cpp \\(layer core\\) includes a header of the higher layer io")
# The core library does not link the lab's optimiser.
if(BUILD_SHARED_LIBS)
  add_test(NAME core_library_links_no_nlopt
    COMMAND sh -c "readelf -d \"$1\" | grep -q NEEDED && ! readelf -d \"$1\" | grep -qi nlopt" sh $<TARGET_FILE:ponyx>)
  set_tests_properties(core_library_links_no_nlopt PROPERTIES LABELS unit)
  # Hidden visibility: CGAL's and CORE's own functions are not exported.
  add_test(NAME library_exports_no_cgal_functions
    COMMAND sh -c "nm -D --defined-only -C \"$1\" | grep -q 'ponyx::solve' && ! nm -D --defined-only -C \"$1\" | awk '{\$1=\"\"; \$2=\"\"; print}' | grep -Eq '^ +([a-z_]+ )?(CGAL|CORE)::'" sh $<TARGET_FILE:ponyx>)
  set_tests_properties(library_exports_no_cgal_functions PROPERTIES LABELS unit)
endif()

# Every output the CLI gives on the bundled data, and every bundled instance
# and expected result, against the JSON Schemas of docs/schema (and what a
# schema cannot say: lower <= upper, handovers along the chain, line order).
# Debian's python3 with python3-jsonschema (scripts/setup.sh) first.
# A contract check, not a memory check: it runs in the normal build only
# (the sanitizer build runs every CLI test of test_cli).
find_program(PONYX_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(PONYX_PYTHON3 python3)
if(PONYX_SANITIZE)
elseif(PONYX_PYTHON3)
  add_test(NAME json_schemas
    COMMAND ${PONYX_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_schemas.py
            --cli $<TARGET_FILE:ponyx_cli> --data ${PROJECT_SOURCE_DIR}/data
            --schemas ${PROJECT_SOURCE_DIR}/docs/schema --tmp ${CMAKE_CURRENT_BINARY_DIR}/schema-tmp)
  set_tests_properties(json_schemas PROPERTIES LABELS unit TIMEOUT 300)
else()
  message(WARNING "python3 not found: the json_schemas test is not registered")
endif()

# The Python module (src/python) against the CLI, with pytest (Debian's
# python3-pytest). Its timing test (two threads in parallel) runs alone.
if(TARGET ponyx_python)
  set(PONYX_PYTEST_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "PONYX_CLI=$<TARGET_FILE:ponyx_cli>"
      "PONYX_DATA=${PROJECT_SOURCE_DIR}/data" "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1")
  # Speed-ups of threads are measured in bench/, not asserted here: the
  # module's own test that the GIL is released needs no second core.
  add_test(NAME python_module
    COMMAND ${PONYX_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES
    LABELS python ENVIRONMENT "${PONYX_PYTEST_ENV}" TIMEOUT 600)
  # The tour notebook, executed (Debian's jupyter-nbconvert, python3-ipykernel).
  find_program(PONYX_JUPYTER jupyter PATHS /usr/bin NO_DEFAULT_PATH)
  if(PONYX_JUPYTER)
    add_test(NAME python_notebook
      COMMAND ${PONYX_JUPYTER} nbconvert --to notebook --execute
              ${PROJECT_SOURCE_DIR}/examples/notebooks/tour.ipynb
              --output-dir ${CMAKE_CURRENT_BINARY_DIR} --output tour-executed.ipynb)
    set_tests_properties(python_notebook PROPERTIES LABELS python TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PONYX_DATA=${PROJECT_SOURCE_DIR}/data;PYDEVD_DISABLE_FILE_VALIDATION=1")
  else()
    message(WARNING "jupyter not found: the notebook test is not registered")
  endif()
endif()

# GNU parallel (Debian's `parallel`) running batch shards, merged by
# `ponyx merge`: the same bytes as one batch (docs/cli.md "merge").
find_program(PONYX_GNU_PARALLEL parallel)
if(PONYX_GNU_PARALLEL)
  add_test(NAME parallel_recipe
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel_recipe.sh $<TARGET_FILE:ponyx_cli> ${CMAKE_CURRENT_BINARY_DIR}/parallel-tmp)
  set_tests_properties(parallel_recipe PROPERTIES LABELS cli TIMEOUT 300)
else()
  message(WARNING "GNU parallel not found: the parallel_recipe test is not registered")
endif()

# The explorer page in headless Chromium (Debian's chromium and
# python3-websocket, installed by scripts/setup.sh): skipped, and shown as
# skipped, without them. The screenshot stays in <build>/tests/browser.
if(NOT PONYX_SANITIZE AND PONYX_PYTHON3)
  add_test(NAME browser_explorer
    COMMAND ${PONYX_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/browser/explorer_test.py $<TARGET_FILE:ponyx_cli>
            ${CMAKE_CURRENT_BINARY_DIR}/browser)
  set_tests_properties(browser_explorer PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 120 RUN_SERIAL TRUE)
endif()
