// RUN_DIR/live.html: the live view of a run (`bubblebed run --live`), to be
// opened from disk in a browser and projected while the run goes on. One
// static, self-contained file: the newest frame beside the traces of the
// bed height and the probe's pressure so far, the simulated time and how
// far the run is. What it shows comes from RUN_DIR/live_state.js
// (render/live_state.hpp), which the run rewrites at every frame: a page
// opened from disk may not read another file, but it may load a script of
// its folder, so the page loads that script again every 2 s (a query
// string keeps the browser from reusing its copy), shows a frame once it
// has loaded, and stops once the state says the run has ended.
//
// For a test or a script, the page keeps on <body>: data-state (waiting,
// running, finished, stopped, interrupted, failed) and data-polls (the
// loads of the state so far); the frames are the <img> of #frames, each
// trace an <svg> of #traces with a polyline per unbroken stretch.
#pragma once

#include <string>

namespace bubblebed {

constexpr const char* kLivePageFile = "live.html";

std::string live_page_html();

// Writes live_page_html() to RUN_DIR/live.html; returns its path; throws
// FileWriteError when it cannot be written.
std::string write_live_page(const std::string& run_dir);

}  // namespace bubblebed
