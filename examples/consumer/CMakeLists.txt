# An example consumer of ltlc's CMake package: the controller of the paper's
# task is generated at build time from loizou2004.ltlc (regenerated when the
# spec changes) and used in a small kinematic simulation.
#
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=<ltlc prefix>
#   cmake --build build/consumer && build/consumer/consumer
#
# Cross builds: -DLTLC_EXECUTABLE=/path/to/host/ltlc.
cmake_minimum_required(VERSION 3.25)
project(ltlc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(ltlc CONFIG REQUIRED)
ltlc_generate(TARGET paper_controller
              SPEC ${CMAKE_CURRENT_SOURCE_DIR}/loizou2004.ltlc
              NAMESPACE paper)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE paper_controller)
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror
                       -fno-exceptions -fno-rtti)
