# Tests of the common library (pi and the angle wrap, formatting, sizes, reading and atomic writing), and of
# the shipsim commands' inputs and outputs going through it (test_cli_io.cpp runs SHIPSIM_EXE).
add_executable(test_common
  test_math.cpp
  test_format.cpp
  test_file.cpp
  test_cli_io.cpp
)
target_link_libraries(test_common PRIVATE common test_support GTest::gtest_main)
target_compile_definitions(test_common PRIVATE SHIPSIM_EXE="$<TARGET_FILE:shipsim>"
                                               SHIPSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_common shipsim)
shipsim_warnings(test_common)
gtest_discover_tests(test_common DISCOVERY_TIMEOUT 60)
