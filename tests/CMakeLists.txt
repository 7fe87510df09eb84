find_package(GTest REQUIRED)
include(GoogleTest)

function(hdmm_add_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE hdmm::select GTest::gtest_main ${ARGN})
  target_compile_definitions(${name} PRIVATE
    HDMM_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    HDMM_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  # Every test process has a bound (ctest kills it past 900 s).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

add_subdirectory(spatial)
add_subdirectory(model)
add_subdirectory(kinematics)
add_subdirectory(dynamics)
add_subdirectory(trajectory)
add_subdirectory(io)
add_subdirectory(app)
add_subdirectory(emla)
add_subdirectory(study)
add_subdirectory(support)
add_subdirectory(select)
