# Three GoogleTest executables, each TEST registered with ctest by
# gtest_discover_tests; the folders mirror the code:
#   bubblebed_tests         tests/solver/<layer>/ and tests/analysis/ (no VTK)
#   bubblebed_app_tests     tests/app/: the command line, run end to end
#   bubblebed_render_tests  tests/render/ (VTK over OSMesa)
# The tests of one binary share its working directory, so they run one at a
# time (RESOURCE_LOCK); `ctest -j 2` runs two binaries side by side.
include(GoogleTest)
file(GLOB_RECURSE BUBBLEBED_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/solver/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/solver/*_support.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_*.cpp)
add_executable(bubblebed_tests ${BUBBLEBED_TEST_SOURCES})
target_link_libraries(bubblebed_tests PRIVATE bubblebed_solver bubblebed_analysis GTest::gtest_main)
target_compile_definitions(bubblebed_tests PRIVATE BUBBLEBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(bubblebed_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 RESOURCE_LOCK bubblebed_tests)
add_subdirectory(app)
add_subdirectory(render)

# The documentation's runnable command blocks, on a small bed
# (tests/docs/run_doc_commands.py): a renamed option or file fails here.
find_program(BUBBLEBED_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME Docs.RunnableCommandBlocksRun
         COMMAND ${BUBBLEBED_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_doc_commands.py
                 --app $<TARGET_FILE:bubblebed> --source ${PROJECT_SOURCE_DIR})
set_tests_properties(Docs.RunnableCommandBlocksRun PROPERTIES TIMEOUT 900)

# The students' notebooks and their helper, on small sweeps (tests/notebooks/).
add_subdirectory(notebooks)
