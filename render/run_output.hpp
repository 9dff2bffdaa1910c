// render/run_output.hpp: the output of a run, on its own thread.
//
// The time loop hands over owning snapshots (only the fields asked for);
// one worker thread owns every VTK object (the series writers and the
// scene renderers with their OSMesa contexts) and writes the .vtu/.vti
// series with their .pvd files and the PNG frames while the solver runs
// on. The queue holds at most two snapshots: when drawing falls behind, the
// solver waits, and that wait is measured and reported. finish() drains
// the queue and makes the animations. With a live state (live_state.hpp),
// the worker tells it of each frame once the frame's files are complete.
#pragma once

#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/movie.hpp"
#include "render/output_fields.hpp"
#include "render/scenes.hpp"
#include "render/series_reader.hpp"

namespace bubblebed::render {

class LiveState;

// The time span frames are drawn in (frame_start, frame_end).
struct FrameSpan {
  double start = 0.0;  // s, the first frame instant at or after it
  double end = 0.0;    // s, the last at or before it; 0 = to the end of the run
  // start <= t <= end, to 1e-9 s (the times of a series are step counts
  // times cfd_dt, rounded).
  bool holds(double t) const;
};

struct OutputOptions {
  bool series = false;                 // write particles.pvd and fields.pvd
  OutputSelection fields;              // which fields the series hold
  bool frames = false;                 // render PNG frames
  std::vector<Scene> scenes;           // which frames
  SceneOptions scene;                  // size, colours, ranges
  FrameSpan frame_span;                // render_saved_series draws only these instants (a
                                       // run submits only these: app's OutputPlan)
  bool movie = true;                   // the animations at finish()
  std::vector<MovieFormat> movie_formats = {MovieFormat::mp4, MovieFormat::gif};
  int movie_fps = 25;
};

// What one output instant carries (empty vectors: not asked for).
struct Snapshot {
  ParticleData particles;
  FieldData fields;
  bool series = false;  // write it to the series
  bool frame = false;   // draw it
  long frame_index = 0; // frames/<scene>_<index>.png
  double time = 0.0;    // s, the instant's simulated time
};

struct OutputStats {
  long series_written = 0, frames_written = 0;
  double series_ms = 0.0;        // writing .vtu/.vti/.pvd
  FrameTiming frame_ms;          // summed over frames
  double solver_wait_ms = 0.0;   // the solver blocked on a full queue
  std::vector<std::string> movies, notes;
};

class RunOutput {
 public:
  // Series resume after `restart_time` when restarting (entries up to it
  // kept). `live`, if any, is told of every frame on the output thread, and
  // must outlive this.
  RunOutput(const std::string& run_dir, const OutputOptions& options, double bed_width,
            double bed_height, bool restart, double restart_time, LiveState* live = nullptr);
  ~RunOutput();
  RunOutput(const RunOutput&) = delete;
  RunOutput& operator=(const RunOutput&) = delete;

  void submit(Snapshot&& s);
  // Drains the queue, stops the worker, makes the movies; returns the
  // totals. Rethrows an error of the worker.
  OutputStats finish();

 private:
  void work();
  void write(const Snapshot& s);
  // The frames of scene k the animation is made of: a restarted run's are
  // all in frames/ (the part before the restart too), else the ones drawn
  // here (bubblebed render: the span's, not the run's frames beside them).
  std::vector<std::string> movie_frames(std::size_t k) const;
  // Tells the live page of a frame; a page that cannot be written is a
  // note, and is left alone from then on: a viewing aid does not stop a run.
  void write_live_state(const std::vector<std::string>& files, double time);

  std::string dir_;
  OutputOptions options_;
  double width_, height_;
  bool restart_;
  double restart_time_;
  LiveState* live_;
  std::deque<Snapshot> queue_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool done_ = false, finished_ = false;
  std::string error_;
  OutputStats stats_;
  std::vector<std::vector<std::string>> drawn_;  // per scene, the frames drawn here
  std::thread worker_;
};

}  // namespace bubblebed::render

namespace bubblebed::render {

// `bubblebed render RUN_DIR`: frames (and the animations) from the saved
// series of a run, no re-simulation: for every instant of particles.pvd
// (and fields.pvd at the same time) in options.frame_span, each scene of
// `options` into RUN_DIR/frames/<scene>_<index>.png, index = the instant's
// position in the series. Throws BadInput when the series are missing or
// hold no instant in the span, std::runtime_error when one is unreadable.
OutputStats render_saved_series(const std::string& run_dir, const OutputOptions& options);

}  // namespace bubblebed::render
