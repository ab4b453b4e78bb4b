# libFuzzer targets (FINGERGAIT_FUZZ, clang only; README.md says how to run them): the
# scenario loader, the points-file reader, the wrench-file reader and the force-closure
# tests. `cmake --build DIR --target fuzz` builds the four and the libraries they need.
set(FINGERGAIT_FUZZ_TARGETS scenario points wrenches force_closure)
add_custom_target(fuzz)
foreach(name ${FINGERGAIT_FUZZ_TARGETS})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE fingergait::core)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  fingergait_target_defaults(fuzz_${name})
  add_dependencies(fuzz fuzz_${name})
endforeach()
target_link_libraries(fuzz_scenario PRIVATE fingergait::record)
# The exact rational oracle, compiled in (it uses only core's public types and GMP).
target_sources(fuzz_force_closure PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/exact_oracle.cpp)
target_include_directories(fuzz_force_closure PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fuzz_force_closure PRIVATE fingergait_gmp)
