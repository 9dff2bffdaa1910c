# bubblebed_app_tests: the command line (app/), parsed and run end to end.
# `bubblebed run` can draw frames: the glX shim and exported symbols as for
# the app (render/glx_shim.cpp); the interrupt test starts the app itself.
include(GoogleTest)
file(GLOB BUBBLEBED_APP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(bubblebed_app_tests ${BUBBLEBED_APP_TEST_SOURCES})
target_link_libraries(bubblebed_app_tests PRIVATE bubblebed_glx_shim bubblebed_cli GTest::gtest_main)
set_target_properties(bubblebed_app_tests PROPERTIES ENABLE_EXPORTS ON)
target_compile_definitions(bubblebed_app_tests PRIVATE
  BUBBLEBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BUBBLEBED_APP="$<TARGET_FILE:bubblebed>"
  BUBBLEBED_VERSION="${PROJECT_VERSION}")
add_dependencies(bubblebed_app_tests bubblebed)
gtest_discover_tests(bubblebed_app_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 RESOURCE_LOCK bubblebed_app_tests)

# The live page of a run (`bubblebed run --live`) in headless Chromium over
# the DevTools protocol (tests/app/live_page.py): it shows a frame and the
# traces, follows the run to a newer frame without being reloaded, and says
# when the run has ended. It shares the app tests' directory, so their lock.
find_program(BUBBLEBED_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME LivePage.FollowsARunInHeadlessChromium
         COMMAND ${BUBBLEBED_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/live_page.py
                 --app $<TARGET_FILE:bubblebed>
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(LivePage.FollowsARunInHeadlessChromium PROPERTIES
                     TIMEOUT 120 RESOURCE_LOCK bubblebed_app_tests)
