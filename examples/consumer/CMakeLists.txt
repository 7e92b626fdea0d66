# SPDX-License-Identifier: LGPL-3.0-or-later
# A program that links the installed ponyx library through its CMake package.
cmake_minimum_required(VERSION 3.16)
project(ponyx_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ponyx 0.2 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ponyx::ponyx)
