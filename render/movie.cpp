// render/movie.cpp: vtkOggTheoraWriter, and ffmpeg over symlinked frames.
//
// ffmpeg reads numbered frames from a printf pattern, so the frames are
// linked as DIR/000000.png, ... in a temporary directory next to the
// output, which is removed afterwards.
#include "render/movie.hpp"

#include <cstdlib>
#include <filesystem>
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

// Runs ffmpeg on the linked frames; true when `out` was made.
bool run_ffmpeg(const std::string& ffmpeg, const std::string& pattern, int fps,
                const std::string& filters, const std::string& out) {
  std::ostringstream cmd;
  cmd << quoted(ffmpeg) << " -y -loglevel error -framerate " << fps << " -i " << quoted(pattern)
      << " " << filters << " " << quoted(out);
  return std::system(cmd.str().c_str()) == 0 && fs::exists(out);
}

void ffmpeg_movies(const std::string& ffmpeg, const std::vector<std::string>& frames,
                   const std::string& out_base, int fps, MovieReport& report) {
  const fs::path links = out_base + ".frames.tmp";
  fs::remove_all(links);
  fs::create_directories(links);
  char name[32];
  for (std::size_t i = 0; i < frames.size(); ++i) {
    std::snprintf(name, sizeof name, "%06zu.png", i);
    fs::create_symlink(fs::absolute(frames[i]), links / name);
  }
  const std::string pattern = (links / "%06d.png").string();
  // H.264 needs even sizes; yuv420p plays everywhere.
  const std::string mp4 = "-vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' -c:v libx264 -pix_fmt yuv420p";
  const std::string gif = "-vf 'split[a][b];[a]palettegen[p];[b][p]paletteuse'";
  for (const auto& [ext, filters] : {std::pair{".mp4", mp4}, std::pair{".gif", gif}}) {
    const std::string out = out_base + ext;
    if (run_ffmpeg(ffmpeg, pattern, fps, filters, out))
      report.written.push_back(out);
    else
      report.notes.push_back(std::string("ffmpeg failed: no ") + ext);
  }
  fs::remove_all(links);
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

MovieReport make_movies(const std::vector<std::string>& frames, const std::string& out_base,
                        int frames_per_second) {
  if (frames.empty()) throw std::invalid_argument("make_movies: no frames");
  MovieReport report;
  const std::string ogv = out_base + ".ogv";
  if (write_ogv(frames, ogv, frames_per_second))
    report.written.push_back(ogv);
  else
    report.notes.push_back("Ogg Theora writer failed: no .ogv");
  const std::string ffmpeg = find_ffmpeg();
  if (ffmpeg.empty())
    report.notes.push_back("ffmpeg not found: no .mp4/.gif");
  else
    ffmpeg_movies(ffmpeg, frames, out_base, frames_per_second, report);
  return report;
}

}  // namespace bubblebed::render
