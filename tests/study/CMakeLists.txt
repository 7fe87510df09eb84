hdmm_add_test(test_payload_study test_payload_study.cpp)
hdmm_add_test(test_map_energy test_map_energy.cpp)
hdmm_add_test(test_sweep test_sweep.cpp)
target_sources(test_sweep PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/heap_counter.cpp)
