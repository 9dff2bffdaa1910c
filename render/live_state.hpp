// render/live_state.hpp: RUN_DIR/live_state.js, what the live page of a run
// (report/live_page.hpp, RUN_DIR/live.html) shows: the newest frame, the
// simulated time, traces of diagnostics.csv so far, and whether the run has
// ended.
//
// A page opened from disk (file://) may not read a file of its folder, but
// it may run a script of it: the state is a script that sets one global,
//   window.bubblebedLive = {"run": ..., "state": "running", "time": 0.48,
//     "end_time": 6, "frames": ["frames/combined_000024.png"],
//     "traces": [{"label": ..., "unit": ..., "column": ..., "points": [t0, v0, t1, v1, ...]}],
//     "message": ..., "written_ms": ...}
// which the page loads again every few seconds. It is rewritten whole
// (util/durable_file.hpp), so the page never reads half of it, and only
// once the files of a frame are complete, so it never names half a PNG.
//
// The traces are columns of diagnostics.csv read as the run appends them
// (analysis/csv_tail.hpp), on the output thread, at each frame: the time
// loop does nothing for them. While the run goes on they end at the
// frame's time (the curve ends at the instant the frame shows); a long
// run's are thinned to the smallest and largest value of each of at most
// kMostPoints / 2 spans of rows, so the file stays small and the envelope
// of a fast signal is kept.
#pragma once

#include <string>
#include <vector>

#include "analysis/csv_tail.hpp"

namespace bubblebed::render {

// One trace of the page: a column of diagnostics.csv in the unit shown.
struct LiveTrace {
  std::string column;  // the column's header ("bed_height_p99_m")
  std::string label;   // what the axis says ("bed height")
  std::string unit;    // the unit shown ("cm")
  double scale = 1.0;  // shown value = scale * the column's value
};

struct LiveSetup {
  std::string run_dir;      // where live_state.js goes
  std::string title;        // the run's name on the page
  std::string diagnostics;  // the path of diagnostics.csv
  std::string time_column;  // its column of the simulated time ("t_s")
  double end_time = 0.0;    // s
  std::vector<LiveTrace> traces;
};

enum class LiveEnd { finished, stopped, interrupted, failed };

constexpr const char* kLiveStateFile = "live_state.js";
// Points per trace in the file, at most (about twice a projector's width
// in pixels of a half-screen chart).
constexpr std::size_t kMostPoints = 2000;

// The state of one run. Not thread-safe: the output thread calls
// frame_written() while the run goes on, the run calls ended() after that
// thread has stopped. Throws FileWriteError when the file cannot be
// written, AnalysisError when diagnostics.csv lacks a trace's column.
class LiveState {
 public:
  // Writes the state of a run with no frame yet.
  explicit LiveState(LiveSetup setup);
  // The files of the frame at simulated time `time` [s] are complete
  // (paths relative to the run directory, one per scene).
  void frame_written(const std::vector<std::string>& files, double time);
  // The run has ended; `message` says how, for the page.
  void ended(LiveEnd end, const std::string& message);

 private:
  void write(double until);  // the rows up to `until` [s]

  LiveSetup setup_;
  CsvTail diagnostics_;
  std::vector<std::vector<double>> rows_;  // the time, then each trace's column
  std::vector<std::string> frames_;
  double time_ = -1.0;  // s, the newest frame's; < 0: none yet
  const char* state_ = "running";
  std::string message_;
};

}  // namespace bubblebed::render
