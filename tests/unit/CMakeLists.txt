set(TEST_LIBRARIES pbx-core)
include_directories(${CMAKE_SOURCE_DIR}/tests)
deal_ii_pickup_tests()
