find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
add_executable(hdmm_cli main.cpp kinematics_command.cpp emla_map_command.cpp emla_command.cpp run_command.cpp
  check_command.cpp select_command.cpp interrupt.cpp output_target.cpp
  staging_dir.cpp)
set_target_properties(hdmm_cli PROPERTIES OUTPUT_NAME hdmm)
target_link_libraries(hdmm_cli PRIVATE hdmm::select CLI11::CLI11 Threads::Threads)
target_compile_definitions(hdmm_cli PRIVATE HDMM_REFERENCE_CONFIG="${PROJECT_SOURCE_DIR}/configs/xs031.yaml")
hdmm_unity_build(hdmm_cli)
