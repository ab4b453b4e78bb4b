# The fingergait command-line program.
add_executable(fingergait main.cpp errors.cpp fc_command.cpp atlas_command.cpp run_command.cpp compare_command.cpp render_command.cpp plan_command.cpp export_command.cpp sweep_command.cpp view_command.cpp interrupt.cpp parse.cpp progress.cpp)
target_link_libraries(fingergait PRIVATE fingergait::core fingergait::sim fingergait::record fingergait::plan fingergait::render fingergait::figures fingergait::mjcf CLI11::CLI11 nlohmann_json::nlohmann_json)
fingergait_target_defaults(fingergait)
install(TARGETS fingergait RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The commands compiled in two translation units rather than fourteen: each command's file
# includes CLI11, header-only, whose code each translation unit compiled again (10–20 s a file
# in the sanitizer build; 158 s of CPU for the program's objects there, 45 s so).
set_target_properties(fingergait PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
