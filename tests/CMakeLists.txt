# One GoogleTest executable for the whole suite, each TEST registered with
# ctest by gtest_discover_tests.
include(GoogleTest)
file(GLOB BUBBLEBED_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(bubblebed_tests ${BUBBLEBED_TEST_SOURCES})
# the app tests run `bubblebed run`, which can draw frames: the glX shim
# and exported symbols as for the app (render/glx_shim.cpp)
target_link_libraries(bubblebed_tests PRIVATE bubblebed_glx_shim bubblebed_cli bubblebed_solver
                      GTest::gtest_main)
set_target_properties(bubblebed_tests PROPERTIES ENABLE_EXPORTS ON)
target_compile_definitions(bubblebed_tests PRIVATE
  BUBBLEBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BUBBLEBED_APP="$<TARGET_FILE:bubblebed>")
add_dependencies(bubblebed_tests bubblebed)  # the interrupt test runs the app itself
gtest_discover_tests(bubblebed_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600)
add_subdirectory(render)
