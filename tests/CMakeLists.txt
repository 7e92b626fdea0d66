find_package(GTest REQUIRED)
include(GoogleTest)

function(ponyx_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ponyx::ponyx GTest::gtest GTest::gtest_main mpfr gmp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${PONYX_WARN_FLAGS})
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

ponyx_test(test_random_reference test_random_reference.cpp)
ponyx_test(test_two_robot test_two_robot.cpp)
ponyx_test(test_io test_io.cpp)
