# Runs the built `hdmm` executable; needs the app (HDMM_BUILD_APP).
if(NOT TARGET hdmm_cli)
  return()
endif()
hdmm_add_test(test_kinematics_command test_kinematics_command.cpp)
target_compile_definitions(test_kinematics_command PRIVATE HDMM_CLI="$<TARGET_FILE:hdmm_cli>")
add_dependencies(test_kinematics_command hdmm_cli)

hdmm_add_test(test_emla_map_command test_emla_map_command.cpp)
target_compile_definitions(test_emla_map_command PRIVATE HDMM_CLI="$<TARGET_FILE:hdmm_cli>")
add_dependencies(test_emla_map_command hdmm_cli)

hdmm_add_test(test_emla_command test_emla_command.cpp)
target_compile_definitions(test_emla_command PRIVATE HDMM_CLI="$<TARGET_FILE:hdmm_cli>")
add_dependencies(test_emla_command hdmm_cli)

find_package(nlohmann_json 3 REQUIRED)
hdmm_add_test(test_run_command test_run_command.cpp nlohmann_json::nlohmann_json)
target_compile_definitions(test_run_command PRIVATE HDMM_CLI="$<TARGET_FILE:hdmm_cli>")
add_dependencies(test_run_command hdmm_cli)

hdmm_add_test(test_summary_schema test_summary_schema.cpp nlohmann_json::nlohmann_json)
target_compile_definitions(test_summary_schema PRIVATE HDMM_CLI="$<TARGET_FILE:hdmm_cli>"
  HDMM_SCHEMA_DIR="${PROJECT_SOURCE_DIR}/schemas")
add_dependencies(test_summary_schema hdmm_cli)

# The bad-config corpus: one test per tests/data/bad/*.expected, listed when the test is built,
# so a change of the corpus rebuilds it.
hdmm_add_test(test_bad_corpus test_bad_corpus.cpp)
target_compile_definitions(test_bad_corpus PRIVATE HDMM_CLI="$<TARGET_FILE:hdmm_cli>")
add_dependencies(test_bad_corpus hdmm_cli)
file(GLOB hdmm_bad_corpus CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tests/data/bad/*")
set_property(SOURCE test_bad_corpus.cpp APPEND PROPERTY OBJECT_DEPENDS ${hdmm_bad_corpus})

hdmm_add_test(test_interrupt test_interrupt.cpp)
target_compile_definitions(test_interrupt PRIVATE HDMM_CLI="$<TARGET_FILE:hdmm_cli>")
add_dependencies(test_interrupt hdmm_cli)

hdmm_add_test(test_safe_outputs test_safe_outputs.cpp)
target_compile_definitions(test_safe_outputs PRIVATE HDMM_CLI="$<TARGET_FILE:hdmm_cli>")
add_dependencies(test_safe_outputs hdmm_cli)

hdmm_add_test(test_reproducible_outputs test_reproducible_outputs.cpp)
target_compile_definitions(test_reproducible_outputs PRIVATE HDMM_CLI="$<TARGET_FILE:hdmm_cli>")
add_dependencies(test_reproducible_outputs hdmm_cli)
