# A study of one's own written against the installed dem2d engine.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<dem2d's install prefix> -DCMAKE_BUILD_TYPE=Release
#   cmake --build build && ./build/own_study
cmake_minimum_required(VERSION 3.18)
project(own_study LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# dem2d::dem2d brings the headers, the static library, its dependencies and the compile options
# its headers need (-march, no FMA, no contraction: the engine's bits).
find_package(dem2d 0.1 REQUIRED)

add_executable(own_study own_study.cpp)
target_link_libraries(own_study PRIVATE dem2d::dem2d)
