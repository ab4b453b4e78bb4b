# A program built against the INSTALLED fingergait package, the way another project uses it:
# find_package and the exported targets it names, nothing from fingergait's source or build
# tree. scripts/check_package.sh installs fingergait, configures this with
# CMAKE_PREFIX_PATH=<prefix>, builds it and runs it.
cmake_minimum_required(VERSION 3.25)
project(fingergait_consumer LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(fingergait 0.1 REQUIRED)

add_executable(fingergait_consumer main.cpp)
target_compile_options(fingergait_consumer PRIVATE -Wall -Wextra -Werror)
target_link_libraries(fingergait_consumer PRIVATE
  fingergait::core fingergait::contact fingergait::sim fingergait::record fingergait::render
  fingergait::figures fingergait::mjcf)
