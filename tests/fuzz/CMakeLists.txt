# SPDX-License-Identifier: LGPL-3.0-or-later
# libFuzzer harnesses (built with -DPONYX_FUZZ=ON and clang; run by scripts/fuzz.sh).
foreach(name fuzz_parse fuzz_solve fuzz_batch)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ponyx::ponyx nlohmann_json::nlohmann_json)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
endforeach()
