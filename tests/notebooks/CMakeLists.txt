# The notebooks of notebooks/ and their helper python/bubblebed_results.py,
# run by Debian's python3 and jupyter (scripts/install-deps.sh installs them
# with pandas, matplotlib and the kernel).
#   Notebooks.HelperReadsResults  the helper's units against a short run and
#                                 the exercises' summaries, its figures, its errors
#   Notebooks.RunOnSmallSweeps    every notebook executed on a small sweep of its
#                                 key (two runs at a time: both cores)
find_program(BUBBLEBED_JUPYTER jupyter PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME Notebooks.HelperReadsResults
         COMMAND ${BUBBLEBED_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_results_helper.py
                 --app $<TARGET_FILE:bubblebed> --source ${PROJECT_SOURCE_DIR})
add_test(NAME Notebooks.RunOnSmallSweeps
         COMMAND ${BUBBLEBED_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_notebooks.py
                 --app $<TARGET_FILE:bubblebed> --jupyter ${BUBBLEBED_JUPYTER}
                 --source ${PROJECT_SOURCE_DIR})
set_tests_properties(Notebooks.HelperReadsResults PROPERTIES TIMEOUT 120)
set_tests_properties(Notebooks.RunOnSmallSweeps PROPERTIES TIMEOUT 300 PROCESSORS 2)
