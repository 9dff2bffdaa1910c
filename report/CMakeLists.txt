# report/: the pages of a run and of a sweep (report.html: the case, the
# analysis, the plots, the frames, the movies; live.html, the live view of a
# run) and the Markdown they show as HTML. Between the commands (app/) and
# what they show (analysis/, render/): given the case and the run directory,
# it reads only what the run wrote.
add_library(bubblebed_report STATIC
  html_page.cpp
  live_page.cpp
  markdown_html.cpp
  run_report.cpp
  sweep_report.cpp
)
target_include_directories(bubblebed_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bubblebed_report PUBLIC bubblebed_solver)
