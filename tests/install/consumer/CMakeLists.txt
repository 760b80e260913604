# A program outside the rotorwake tree that uses the installed package (tests/install/install_test.sh).
cmake_minimum_required(VERSION 3.25)
project(rotorwake_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(rotorwake 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE rotorwake::solver)
