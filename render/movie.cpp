// render/movie.cpp: vtkOggTheoraWriter, and ffmpeg over symlinked frames.
//
// ffmpeg reads numbered frames from a printf pattern, so the frames are
// linked as DIR/000000.png, ... in a temporary directory next to the
// output, which is removed afterwards.
#include "render/movie.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <future>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <vtkNew.h>
#include <vtkOggTheoraWriter.h>
#include <vtkPNGReader.h>

namespace bubblebed::render {

namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool write_ogv(const std::vector<std::string>& frames, const std::string& path, int fps) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(frames.front().c_str());
  vtkNew<vtkOggTheoraWriter> writer;
  writer->SetInputConnection(reader->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->SetRate(fps);
  writer->SetQuality(2);
  writer->SetSubsampling(0);
  writer->Start();
  for (const std::string& f : frames) {
    reader->SetFileName(f.c_str());
    reader->Modified();
    writer->Write();
  }
  writer->End();
  return writer->GetError() == 0 && fs::exists(path);
}

// Links frames 0, step, 2 step, ... as DIR/000000.png, 000001.png, ...;
// returns the printf pattern ffmpeg reads them by.
std::string link_frames(const std::vector<std::string>& frames, const fs::path& dir, int step) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  char name[32];
  for (std::size_t i = 0, k = 0; i < frames.size(); i += step, ++k) {
    std::snprintf(name, sizeof name, "%06zu.png", k);
    fs::create_symlink(fs::absolute(frames[i]), dir / name);
  }
  return (dir / "%06d.png").string();
}

// The encoder options of each ffmpeg format, after the input.
std::string ffmpeg_options(MovieFormat format) {
  if (format == MovieFormat::mp4)  // H.264 needs even sizes; yuv420p plays everywhere;
    // veryfast: a twice faster encoder than x264's default medium, with
    // a file of about the same size on these frames (measured: 2.4 s
    // against 5.1 s, 4.09 MB against 4.13 MB for 251 frames at 960x540)
    return "-vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' -c:v libx264 -preset veryfast "
           "-pix_fmt yuv420p -movflags +faststart";  // the index first: plays while it downloads
  // gif: scaled down, one palette of what moves (stats_mode=diff), ordered
  // dither and only the changed rectangle stored per frame (smaller files
  // than error diffusion), looping for ever (-loop 0)
  const std::string width = std::to_string(kGifMaxWidth);
  return "-vf " +
         quoted("scale='min(" + width + ",iw)':-1:flags=lanczos,split[a][b];[a]palettegen="
                "stats_mode=diff[p];[b][p]paletteuse=dither=bayer:bayer_scale=5:diff_mode="
                "rectangle") +
         " -loop 0";
}

// Runs ffmpeg on the frames (a gif on every kGifFrameStep-th, at
// fps / kGifFrameStep); true when `out` was made.
bool run_ffmpeg(const std::string& ffmpeg, const std::vector<std::string>& frames,
                MovieFormat format, const std::string& out, int fps) {
  const int step = format == MovieFormat::gif ? kGifFrameStep : 1;
  const fs::path links = out + ".frames.tmp";
  const std::string pattern = link_frames(frames, links, step);
  std::ostringstream cmd;
  // -nostdin: ffmpeg would read keys from the terminal (and stop a run in
  // the background)
  cmd << quoted(ffmpeg) << " -nostdin -y -loglevel error -framerate " << fps << "/" << step
      << " -i " << quoted(pattern) << " " << ffmpeg_options(format) << " " << quoted(out);
  fs::remove(out);
  const bool made = std::system(cmd.str().c_str()) == 0 && fs::exists(out);
  fs::remove_all(links);
  return made;
}

}  // namespace

std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "ffmpeg";
    if (access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate))
      return candidate.string();
  }
  return "";
}

std::string movie_tool_problem(const std::vector<MovieFormat>& formats, const std::string& ffmpeg) {
  if (!ffmpeg.empty()) return "";
  std::string needing;
  for (MovieFormat f : formats)
    if (f != MovieFormat::ogv)
      needing += std::string(needing.empty() ? "" : " and ") + name_of(kMovieFormats, f);
  if (needing.empty()) return "";
  return "movie_formats asks for " + needing +
         ", which need ffmpeg, and ffmpeg was not found on PATH: install it "
         "(scripts/install-deps.sh, or apt-get install ffmpeg), or set movie_formats = ogv "
         "(VTK's Ogg Theora, no ffmpeg), or movie_fps = 0 (no animation)";
}

namespace {

// One format's movie: "" when made, else the note saying why not.
std::string make_movie(const std::vector<std::string>& frames, const std::string& ffmpeg,
                       MovieFormat format, const std::string& out, int frames_per_second) {
  const std::string ext = std::string(".") + name_of(kMovieFormats, format);
  if (format == MovieFormat::ogv)
    return write_ogv(frames, out, frames_per_second) ? "" : "Ogg Theora writer failed: no " + ext;
  if (ffmpeg.empty()) return "ffmpeg not found on PATH: no " + ext;
  try {  // the links to the frames in a directory beside the output
    return run_ffmpeg(ffmpeg, frames, format, out, frames_per_second) ? ""
                                                                      : "ffmpeg failed: no " + ext;
  } catch (const fs::filesystem_error& e) {
    return std::string("cannot link the frames for ffmpeg (") + e.what() + "): no " + ext;
  }
}

}  // namespace

MovieReport make_movies(const std::vector<std::string>& frames, const std::string& out_base,
                        const std::vector<MovieFormat>& formats, int frames_per_second) {
  if (frames.empty()) throw std::invalid_argument("make_movies: no frames");
  if (frames_per_second <= 0)
    throw std::invalid_argument("make_movies: frames_per_second must be > 0");
  const std::string ffmpeg = find_ffmpeg();
  // each ffmpeg encoder is a process of its own: they run side by side,
  // and VTK's ogv here meanwhile
  const auto out_of = [&](MovieFormat f) { return out_base + "." + name_of(kMovieFormats, f); };
  std::vector<std::future<std::string>> encoders(formats.size());
  for (std::size_t k = 0; k < formats.size(); ++k)
    if (formats[k] != MovieFormat::ogv)
      encoders[k] = std::async(std::launch::async, make_movie, std::cref(frames),
                               std::cref(ffmpeg), formats[k], out_of(formats[k]),
                               frames_per_second);
  std::vector<std::string> notes(formats.size());
  for (std::size_t k = 0; k < formats.size(); ++k)
    if (!encoders[k].valid())
      notes[k] = make_movie(frames, ffmpeg, formats[k], out_of(formats[k]), frames_per_second);
  for (std::size_t k = 0; k < formats.size(); ++k)
    if (encoders[k].valid()) notes[k] = encoders[k].get();
  MovieReport report;
  for (std::size_t k = 0; k < formats.size(); ++k) {
    if (notes[k].empty()) {
      report.written.push_back(out_of(formats[k]));
    } else {
      report.notes.push_back(notes[k]);
    }
  }
  return report;
}

}  // namespace bubblebed::render
