# Compiler settings shared by every fingergait target.
#
# fingergait_target_defaults(<target>) applies the warning set, -Werror when
# FINGERGAIT_WERROR is on, and the sanitizers when FINGERGAIT_SANITIZE or FINGERGAIT_FUZZ
# is on.
# Floating-point contraction is off everywhere: a fused multiply-add changes the
# last bit of a result, and the determinism contract promises byte-identical output.

add_compile_options(-ffp-contract=off)
# LLVM's linker where it is there (Debian's lld, scripts/install_deps.sh): the test command
# links about 90 executables in each of its builds, and one of the sanitizer build's takes
# ld.bfd 2.6 s against lld's 0.8 s. The code linked is the same, so are the outputs.
include(CheckLinkerFlag)
check_linker_flag(CXX "-fuse-ld=lld" FINGERGAIT_HAVE_LLD)
if(FINGERGAIT_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()
if(FINGERGAIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # GCC's -Wmaybe-uninitialized is unreliable under the sanitizers' instrumentation (its
  # manual says so): GCC 12 flags std::variant<RollPhase, GaitPhase>'s move of a RollPhase
  # as reading GaitPhase members. The Release build keeps the warning, as an error.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# FINGERGAIT_FUZZ builds the libFuzzer targets of tests/fuzz (clang only): every target is
# compiled with libFuzzer's coverage hooks and ASan/UBSan (undefined behaviour aborts), and
# the fuzz executables link libFuzzer itself (tests/fuzz/CMakeLists.txt).
option(FINGERGAIT_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(FINGERGAIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR
      "FINGERGAIT_FUZZ needs clang for libFuzzer, but the compilers are ${CMAKE_C_COMPILER_ID} "
      "and ${CMAKE_CXX_COMPILER_ID}; configure a fresh build directory with "
      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh does)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

function(fingergait_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  # GCC 12's -Wrestrict misfires inside libstdc++ on std::string concatenation at -O3
  # ("const char*" + std::string&&, operator+= after a replace: __builtin_memcpy "accessing
  # 9223372036854775809 or more bytes ... may overlap"), a known false positive of the
  # optimiser (GCC bugs 105329 and 105651; GCC 13 has the fix). A Release build (-O3) with
  # FINGERGAIT_WERROR stopped on them, in sim/src/grasp.cpp first. The code is correct and
  # the warning points into libstdc++'s inlined string code, so rewriting every
  # concatenation in every module would only dodge the optimiser's path: the warning is off
  # for GCC 12 alone, other compilers and GCC versions keep it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(FINGERGAIT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# fingergait_test_data(<target>): the one way a test, a benchmark or a test-support library
# finds the project's data (scenarios/, tests/golden/, tests/bad/, ...) and the built program:
# tests/support/test_paths.h's FINGERGAIT_SOURCE_DIR and FINGERGAIT_EXE, from the library
# fingergait_test_paths (tests/support/CMakeLists.txt).
function(fingergait_test_data target)
  target_link_libraries(${target} PRIVATE fingergait_test_paths)
endfunction()

# fingergait_add_library(<name> SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# A module library fingergait_<name> with the alias fingergait::<name>; its public
# headers live in <module>/include/fingergait/<name>/. The library and those headers are
# installed, the library into the export set fingergaitTargets as fingergait::<name>
# (the package config of the top-level CMakeLists.txt).
include(GNUInstallDirs)
function(fingergait_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(fingergait_${name} ${ARG_SOURCES})
  add_library(fingergait::${name} ALIAS fingergait_${name})
  set_target_properties(fingergait_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(fingergait_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(fingergait_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  fingergait_target_defaults(fingergait_${name})
  # __FILE__ relative to the source tree: FINGERGAIT_DEMAND's messages name
  # sim/src/simulator.cpp, not the directory the library was built in.
  target_compile_options(fingergait_${name} PRIVATE -fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=)
  install(TARGETS fingergait_${name} EXPORT fingergaitTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
