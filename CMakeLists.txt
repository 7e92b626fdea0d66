cmake_minimum_required(VERSION 3.16)
project(ponyx VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Certified exact solver for the pony express (message delivery) problem")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(PONYX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PONYX_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(PONYX_WERROR "Treat warnings as errors" OFF)
option(BUILD_SHARED_LIBS "Build ponyx as a shared library" ON)
set(PONYX_SANITIZE "" CACHE STRING
    "Sanitizers for every target, e.g. address,undefined (scripts/sanitize.sh)")
option(PONYX_FUZZ "Build the libFuzzer harnesses (clang; scripts/fuzz.sh)" OFF)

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
find_path(MPFI_INCLUDE_DIR mpfi.h REQUIRED)
find_library(MPFI_LIBRARY mpfi REQUIRED)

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

# --- the library -----------------------------------------------------------
# CGAL, CORE, MPFI stay private: the public headers need only GMP's C++ types.
add_library(ponyx
  src/number.cpp
  src/io.cpp
  src/certified.cpp
  src/algebraic.cpp
  src/two_robot.cpp
  src/two_robot_fast.cpp
  src/frame.cpp
  src/online.cpp
  src/batch.cpp
  src/ratio.cpp
  src/float_solvers.cpp
  src/validate.cpp
  src/svg.cpp
  src/paper_claims.cpp
  src/n_robot.cpp
  src/graph_delivery.cpp
  src/grid.cpp
  src/compare.cpp
  src/lower_bounds.cpp
  src/solve.cpp)
add_library(ponyx::ponyx ALIAS ponyx)
target_include_directories(ponyx PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(ponyx PRIVATE ${MPFI_INCLUDE_DIR} src)
target_link_libraries(ponyx
  PUBLIC gmpxx gmp
  PRIVATE CGAL::CGAL CGAL::CGAL_Core nlohmann_json::nlohmann_json ${MPFI_LIBRARY} mpfr
          Threads::Threads NLopt::nlopt Eigen3::Eigen)
target_compile_definitions(ponyx PRIVATE CGAL_USE_MPFI)
target_compile_options(ponyx PRIVATE ${PONYX_FP_FLAGS} ${PONYX_WARN_FLAGS} ${PONYX_CGAL_WARN_FLAGS})
set_target_properties(ponyx PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

# --- the command-line tool (thin: parse, call the library, print) ----------
add_executable(ponyx_cli src/cli/main.cpp)
set_target_properties(ponyx_cli PROPERTIES OUTPUT_NAME ponyx)
target_link_libraries(ponyx_cli PRIVATE ponyx::ponyx CLI11::CLI11)
target_compile_options(ponyx_cli PRIVATE ${PONYX_WARN_FLAGS})

# --- install + CMake package (find_package(ponyx) -> ponyx::ponyx) ---------
include(CMakePackageConfigHelpers)
install(TARGETS ponyx EXPORT ponyxTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ponyx_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ponyx DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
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
