# SPDX-License-Identifier: LGPL-3.0-or-later
cmake_minimum_required(VERSION 3.21)
project(ponyx VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Certified exact solver for the pony express (message delivery) problem")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Tests and benchmarks only when ponyx is the top-level project (not when a
# parent project adds it with add_subdirectory or FetchContent).
option(PONYX_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(PONYX_BUILD_BENCH "Build the Google Benchmark programs in bench/" ${PROJECT_IS_TOP_LEVEL})
option(PONYX_WERROR "Treat warnings as errors" OFF)
option(BUILD_SHARED_LIBS "Build ponyx as a shared library" ON)
set(PONYX_SANITIZE "" CACHE STRING
    "Sanitizers for every target, e.g. address,undefined (scripts/sanitize.sh)")
option(PONYX_FUZZ "Build the libFuzzer harnesses (clang; scripts/fuzz.sh)" OFF)
option(PONYX_BUILD_PYTHON "Build the Python module (pybind11, docs/python.md)" ON)

if(PONYX_SANITIZE)
  add_compile_options(-fsanitize=${PONYX_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${PONYX_SANITIZE})
endif()
if(PONYX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PONYX_FUZZ needs clang (CXX=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)

# --- dependencies (Debian packages; scripts/setup.sh installs them) --------
find_package(CGAL 5.5 REQUIRED COMPONENTS Core)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_path(MPFI_INCLUDE_DIR mpfi.h REQUIRED)
find_library(MPFI_LIBRARY mpfi REQUIRED)
find_path(FLINT_INCLUDE_DIR flint/fmpz_poly.h REQUIRED)
find_library(FLINT_LIBRARY flint REQUIRED)

# Floating-point hygiene: interval arithmetic relies on directed rounding,
# so no contraction into FMA and no fast-math anywhere (cf. geogram).
set(PONYX_FP_FLAGS -frounding-math -ffp-contract=off -fno-fast-math)
set(PONYX_WARN_FLAGS -Wall -Wextra -Wpedantic)
if(PONYX_WERROR)
  list(APPEND PONYX_WARN_FLAGS -Werror)
endif()
# GCC 12 reports a false -Wuse-after-free inside CGAL/Handle_with_policy.h
# (reference counting seen through inlining); it is not in ponyx's code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
  set(PONYX_CGAL_WARN_FLAGS -Wno-use-after-free)
endif()

# The settings every library target of ponyx builds with: the private
# headers next to the sources, MPFI, the same CGAL defines in every
# translation unit, directed-rounding hygiene, the warnings, hidden symbols.
function(ponyx_library_settings target)
  target_include_directories(${target} PRIVATE ${MPFI_INCLUDE_DIR} ${FLINT_INCLUDE_DIR} ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${target} PRIVATE CGAL_USE_MPFI)
  target_compile_options(${target} PRIVATE ${PONYX_FP_FLAGS} ${PONYX_WARN_FLAGS} ${PONYX_CGAL_WARN_FLAGS})
  # Only what the ponyx headers declare is exported (include/ponyx/export.hpp).
  set_target_properties(${target} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
                                             CXX_VISIBILITY_PRESET hidden)
endfunction()

# --- the library: layers core <- solvers <- solve <- io (docs/architecture.md) ---
# CGAL, CORE, MPFI, FLINT stay private: the public headers need only GMP's C++ types.
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/ponyx/version.hpp @ONLY)
add_library(ponyx
  src/core/number.cpp
  src/core/ball_decimal.cpp
  src/core/certified.cpp
  src/core/algebraic.cpp
  src/core/flint_poly.cpp
  src/core/instance.cpp
  src/core/polygon.cpp
  src/core/version.cpp
  src/solvers/frame.cpp
  src/solvers/two_robot.cpp
  src/solvers/two_robot_fast.cpp
  src/solvers/online.cpp
  src/solvers/n_robot.cpp
  src/solvers/chain_filter.cpp
  src/solvers/geodesic.cpp
  src/solvers/obstacles.cpp
  src/solvers/obstacle_search.cpp
  src/solvers/graph_delivery.cpp
  src/solvers/graph_delivery_reference.cpp
  src/solvers/grid.cpp
  src/solve/solve.cpp
  src/io/io.cpp
  src/io/batch.cpp
  src/io/figure.cpp
  src/io/text.cpp
  src/io/graph_io.cpp
  src/io/graph_formats.cpp)
add_library(ponyx::ponyx ALIAS ponyx)
target_include_directories(ponyx PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
ponyx_library_settings(ponyx)
target_compile_features(ponyx PUBLIC cxx_std_17)
target_link_libraries(ponyx
  PUBLIC gmpxx gmp
  PRIVATE CGAL::CGAL CGAL::CGAL_Core nlohmann_json::nlohmann_json ${MPFI_LIBRARY} ${FLINT_LIBRARY} mpfr
          Threads::Threads Eigen3::Eigen Boost::graph)

# --- the lab: research tools above the library (float baselines, validation
# campaigns, ratios and worst-case search, paper claims, lower bounds). NLopt
# lives here only. It reads the solvers' private headers (same build tree).
add_library(ponyx_lab
  src/lab/float_solvers.cpp
  src/lab/validate.cpp
  src/lab/ratio.cpp
  src/lab/compare.cpp
  src/lab/paper_claims.cpp
  src/lab/lower_bounds.cpp
  src/lab/relay_family.cpp
  src/lab/json.cpp)
add_library(ponyx::lab ALIAS ponyx_lab)
ponyx_library_settings(ponyx_lab)
set_target_properties(ponyx_lab PROPERTIES EXPORT_NAME lab)
target_link_libraries(ponyx_lab
  PUBLIC ponyx
  PRIVATE CGAL::CGAL nlohmann_json::nlohmann_json ${MPFI_LIBRARY} mpfr NLopt::nlopt Eigen3::Eigen)

# --- the command-line tool (thin: parse, call the library, print) ----------
add_executable(ponyx_cli
  src/cli/main.cpp src/cli/cli.cpp
  src/cli/cmd_solve.cpp src/cli/cmd_plot.cpp src/cli/cmd_batch.cpp
  src/cli/cmd_ratio.cpp src/cli/cmd_worst_case.cpp src/cli/cmd_validate.cpp
  src/cli/cmd_generate.cpp src/cli/cmd_paper_claims.cpp src/cli/cmd_compare.cpp
  src/cli/cmd_merge.cpp src/cli/cmd_graph.cpp src/cli/cmd_serve.cpp
  src/cli/cmd_relay_family.cpp src/cli/huge_pages.cpp)
target_include_directories(ponyx_cli PRIVATE src)
set_target_properties(ponyx_cli PROPERTIES OUTPUT_NAME ponyx
  # an installed ponyx finds its libraries from any prefix
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(ponyx_cli PRIVATE ponyx::lab CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::HTTPLIB)
# The page of `ponyx serve`, embedded (re-read when it changes).
file(READ src/cli/serve/index.html PONYX_SERVE_PAGE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/cli/serve/index.html)
configure_file(src/cli/serve/page.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cli/serve_page.hpp @ONLY)
target_include_directories(ponyx_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_options(ponyx_cli PRIVATE ${PONYX_WARN_FLAGS})

# --- install + CMake package (find_package(ponyx) -> ponyx::ponyx, ponyx::lab)
# --- and pkg-config (ponyx.pc) ----------------------------------------------
include(CMakePackageConfigHelpers)
install(TARGETS ponyx ponyx_lab EXPORT ponyxTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_target_properties(ponyx_lab PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS ponyx_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ponyx DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/ponyx/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ponyx)
install(EXPORT ponyxTargets NAMESPACE ponyx::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ponyx)
configure_package_config_file(cmake/ponyxConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ponyxConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ponyx)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ponyxConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ponyxConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ponyxConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ponyx)
configure_file(cmake/ponyx.pc.in ${CMAKE_CURRENT_BINARY_DIR}/ponyx.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ponyx.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(FILES LICENSE README.md CHANGELOG.md CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})

# (not in sanitizer or fuzzing builds: the interpreter is not instrumented)
if(PONYX_BUILD_PYTHON AND NOT PONYX_SANITIZE AND NOT PONYX_FUZZ)
  add_subdirectory(src/python)
endif()
if(PONYX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PONYX_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PONYX_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
