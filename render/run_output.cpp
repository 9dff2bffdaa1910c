#include "render/run_output.hpp"

#include "solver/util/durable_file.hpp"
#include "solver/util/errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "render/live_state.hpp"
#include "render/movie.hpp"
#include "render/series_writer.hpp"
#include "solver/util/stopwatch.hpp"

namespace bubblebed::render {
namespace {

namespace fs = std::filesystem;

void add(FrameTiming& a, const FrameTiming& b) {
  a.render_ms += b.render_ms;
  a.readback_ms += b.readback_ms;
  a.encode_ms += b.encode_ms;
}

}  // namespace


RunOutput::RunOutput(const std::string& run_dir, const OutputOptions& options, double bed_width,
                     double bed_height, bool restart, double restart_time, LiveState* live)
    : dir_(run_dir),
      options_(options),
      width_(bed_width),
      height_(bed_height),
      restart_(restart),
      restart_time_(restart_time),
      live_(live) {
  if (options_.frames) fs::create_directories(fs::path(dir_) / "frames");
  drawn_.resize(options_.scenes.size());
  worker_ = std::thread([this] { work(); });
}

RunOutput::~RunOutput() {
  if (!finished_) {
    try {
      finish();
    } catch (...) {
    }
  }
}

void RunOutput::submit(Snapshot&& s) {
  const Stopwatch t0;
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < 2 || !error_.empty(); });
  stats_.solver_wait_ms += t0.milliseconds();
  if (!error_.empty()) throw FileWriteError("output: " + error_);
  queue_.push_back(std::move(s));
  changed_.notify_all();
}

// The worker: every VTK object lives and dies on this thread.
void RunOutput::work() {
  try {
    std::unique_ptr<SeriesWriter> particles, fields;
    if (options_.series) {
      particles = std::make_unique<SeriesWriter>(
          restart_ ? SeriesWriter::resume(dir_, "particles", restart_time_ + 1e-12)
                   : SeriesWriter(dir_, "particles"));
      fields = std::make_unique<SeriesWriter>(
          restart_ ? SeriesWriter::resume(dir_, "fields", restart_time_ + 1e-12)
                   : SeriesWriter(dir_, "fields"));
    }
    std::vector<std::unique_ptr<SceneRenderer>> renderers;
    for (Scene sc : options_.scenes)
      renderers.push_back(std::make_unique<SceneRenderer>(sc, options_.scene, width_, height_));
    for (;;) {
      Snapshot s;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [&] { return !queue_.empty() || done_; });
        if (queue_.empty()) break;
        s = std::move(queue_.front());
      }
      const ParticleFrame pf = s.particles.frame();
      const FieldFrame ff = s.fields.frame();
      if (s.series && particles) {
        const Stopwatch t0;
        if (pf.n > 0) particles->write(pf);
        if (ff.nx > 0) fields->write(ff, {ff.porosity != nullptr, options_.scene.bubble_threshold});
        std::lock_guard<std::mutex> lock(mutex_);
        stats_.series_ms += t0.milliseconds();
        ++stats_.series_written;
      }
      if (s.frame) {
        std::vector<std::string> files;  // relative to the run directory
        for (std::size_t k = 0; k < renderers.size(); ++k) {
          char name[64];
          std::snprintf(name, sizeof name, "%s_%06ld.png", name_of(kScenes, options_.scenes[k]),
                        s.frame_index);
          files.push_back((fs::path("frames") / name).string());
          const std::string path = (fs::path(dir_) / files.back()).string();
          const FrameTiming t = renderers[k]->render_png(&pf, &ff, path);
          std::lock_guard<std::mutex> lock(mutex_);
          add(stats_.frame_ms, t);
          ++stats_.frames_written;
          drawn_[k].push_back(path);
        }
        if (live_) write_live_state(files, s.time);
      }
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.pop_front();
      changed_.notify_all();
    }
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = e.what();
    queue_.clear();
    changed_.notify_all();
  }
}

OutputStats RunOutput::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
    changed_.notify_all();
  }
  if (worker_.joinable()) worker_.join();
  finished_ = true;
  if (!error_.empty()) throw FileWriteError("output: " + error_);
  if (options_.frames && options_.movie) {
    for (std::size_t k = 0; k < options_.scenes.size(); ++k) {
      const std::vector<std::string> files = movie_frames(k);
      if (files.size() < 2) continue;
      const MovieReport r = make_movies(
          files, (fs::path(dir_) / name_of(kScenes, options_.scenes[k])).string(),
          options_.movie_formats, options_.movie_fps);
      for (const auto& f : r.written) stats_.movies.push_back(f);
      for (const auto& n : r.notes) stats_.notes.push_back(n);
    }
  }
  return stats_;
}

void RunOutput::write_live_state(const std::vector<std::string>& files, double time) {
  try {
    live_->frame_written(files, time);
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.notes.push_back(std::string("the live page is no longer updated: ") + e.what());
    live_ = nullptr;
  }
}

std::vector<std::string> RunOutput::movie_frames(std::size_t k) const {
  std::vector<std::string> files;
  if (restart_) {
    const std::string prefix = std::string(name_of(kScenes, options_.scenes[k])) + "_";
    for (const auto& e : fs::directory_iterator(fs::path(dir_) / "frames")) {
      const std::string f = e.path().filename().string();
      if (f.rfind(prefix, 0) == 0 && e.path().extension() == ".png")
        files.push_back(e.path().string());
    }
  } else {
    files = drawn_[k];
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool FrameSpan::holds(double t) const {
  constexpr double kTimeTolerance = 1e-9;  // s
  return t >= start - kTimeTolerance && (end <= 0.0 || t <= end + kTimeTolerance);
}

}  // namespace bubblebed::render

namespace bubblebed::render {

OutputStats render_saved_series(const std::string& run_dir, const OutputOptions& options) {
  const fs::path dir(run_dir);
  const fs::path particles_pvd = dir / "particles.pvd", fields_pvd = dir / "fields.pvd";
  if (!fs::exists(particles_pvd) && !fs::exists(fields_pvd))
    throw BadInput("no saved series in " + run_dir +
                   " (particles.pvd, fields.pvd): run with output_interval > 0");
  const std::vector<SeriesEntry> particles =
      fs::exists(particles_pvd) ? read_pvd(particles_pvd.string()) : std::vector<SeriesEntry>{};
  const std::vector<SeriesEntry> fields =
      fs::exists(fields_pvd) ? read_pvd(fields_pvd.string()) : std::vector<SeriesEntry>{};
  OutputOptions o = options;
  o.series = false;
  o.frames = true;
  // the bed from the first file
  double width = 0.0, height = 0.0;
  if (!particles.empty()) {
    const ParticleData p = load_particles((dir / particles.front().file).string());
    width = p.width;
    height = p.height;
  } else if (!fields.empty()) {
    const FieldData f = load_fields((dir / fields.front().file).string());
    width = f.nx * f.dx;
    height = f.ny * f.dy;
  }
  // The instants in the span: their index in the series and their files
  // (the fields file of the same time as the particles file, if any).
  struct Instant {
    long index;
    double time;  // s
    const SeriesEntry *particles, *fields;
  };
  std::vector<Instant> instants;
  const std::size_t n = std::max(particles.size(), fields.size());
  std::size_t k_field = 0;
  for (std::size_t k = 0; k < n; ++k) {
    Instant i{static_cast<long>(k), 0.0, nullptr, nullptr};
    if (k < particles.size()) {
      i.particles = &particles[k];
      i.time = particles[k].time;
    }
    while (k_field < fields.size() && fields[k_field].time < i.time - 1e-9 && k < particles.size())
      ++k_field;
    if (k_field < fields.size() &&
        (k >= particles.size() || std::abs(fields[k_field].time - i.time) < 1e-9)) {
      i.fields = &fields[k_field++];
      if (!i.particles) i.time = i.fields->time;
    }
    if (o.frame_span.holds(i.time)) instants.push_back(i);
  }
  if (instants.empty()) {
    const std::vector<SeriesEntry>& any = particles.empty() ? fields : particles;
    std::ostringstream m;
    m << "no saved instant to draw in " << run_dir << ": ";
    if (any.empty())
      m << "its series are empty";
    else
      m << "frame_start = " << o.frame_span.start << " s, frame_end = " << o.frame_span.end
        << (o.frame_span.end > 0.0 ? " s" : " s (to the end)") << ", and the series holds t = "
        << any.front().time << " to " << any.back().time << " s";
    throw BadInput(m.str());  // the span asked for: frame_start, frame_end
  }
  RunOutput out(run_dir, o, width, height, false, 0.0);
  for (const Instant& i : instants) {
    Snapshot s;
    s.frame = true;
    s.frame_index = i.index;
    s.time = i.time;
    if (i.particles) s.particles = load_particles((dir / i.particles->file).string());
    if (i.fields) s.fields = load_fields((dir / i.fields->file).string());
    out.submit(std::move(s));
  }
  return out.finish();
}

}  // namespace bubblebed::render
