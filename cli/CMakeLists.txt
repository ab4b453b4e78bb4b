add_executable(fingergait main.cpp)
target_link_libraries(fingergait PRIVATE fingergait::core CLI11::CLI11 nlohmann_json::nlohmann_json)
fingergait_target_defaults(fingergait)
