# What the tests share: running a command line (test_support/cli.hpp). Header only.
add_library(test_support INTERFACE)
target_include_directories(test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
