# The fingergait command-line program.
add_executable(fingergait main.cpp errors.cpp fc_command.cpp atlas_command.cpp run_command.cpp compare_command.cpp render_command.cpp plan_command.cpp export_command.cpp sweep_command.cpp view_command.cpp interrupt.cpp parse.cpp progress.cpp)
target_link_libraries(fingergait PRIVATE fingergait::core fingergait::sim fingergait::record fingergait::plan fingergait::render fingergait::figures fingergait::mjcf CLI11::CLI11 nlohmann_json::nlohmann_json)
fingergait_target_defaults(fingergait)
install(TARGETS fingergait RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
