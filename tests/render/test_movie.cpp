// Animations (render/movie.hpp): an .ogv from PNG frames through VTK's Ogg
// Theora writer; with no ffmpeg on PATH a clear note and no .mp4/.gif;
// with an ffmpeg on PATH (here a stand-in script that records its
// arguments) the .mp4 and .gif commands it is given.
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/movie.hpp"
#include "render/png_file.hpp"
#include "tests/render/render_test_support.hpp"

namespace fs = std::filesystem;
using namespace bubblebed::render;

namespace {

std::vector<std::string> make_frames(const fs::path& dir, int count) {
  std::vector<std::string> paths;
  const int w = 160, h = 96;
  for (int k = 0; k < count; ++k) {
    std::vector<std::uint8_t> rgb(3 * w * h, 255);
    for (int row = 0; row < h; ++row)  // a bar moving to the right
      for (int col = 8 * k; col < 8 * k + 16 && col < w; ++col) rgb[3 * (row * w + col)] = 0;
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", k);
    paths.push_back((dir / name).string());
    write_png(paths.back(), rgb, w, h);
  }
  return paths;
}

struct PathGuard {
  explicit PathGuard(const std::string& value) : old(std::getenv("PATH") ? std::getenv("PATH") : "") {
    setenv("PATH", value.c_str(), 1);
  }
  ~PathGuard() { setenv("PATH", old.c_str(), 1); }
  std::string old;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST(Movie, OgvWithoutFfmpegSaysSo) {
  const auto dir = bubblebed::render::test::fresh_dir("movie");
  const auto frames = make_frames(dir, 12);
  PathGuard path((dir / "no_bin").string());
  const MovieReport r = make_movies(frames, (dir / "bar").string(), 12);
  ASSERT_EQ(r.written.size(), 1u);
  EXPECT_EQ(r.written[0], (dir / "bar.ogv").string());
  EXPECT_GT(fs::file_size(dir / "bar.ogv"), 1000u);
  const std::string ogv = slurp(dir / "bar.ogv");
  EXPECT_EQ(ogv.substr(0, 4), "OggS");
  EXPECT_NE(ogv.find("theora"), std::string::npos);  // a Theora stream header
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_EQ(r.notes[0], "ffmpeg not found: no .mp4/.gif");
  EXPECT_FALSE(fs::exists(dir / "bar.mp4"));
}

TEST(Movie, FfmpegOnPathMakesMp4AndGif) {
  const auto dir = bubblebed::render::test::fresh_dir("movie_ffmpeg");
  const auto frames = make_frames(dir, 5);
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  {
    // Records each call's arguments one per line and creates the output (the last one).
    std::ofstream script(bin / "ffmpeg");
    script << "#!/bin/sh\nfor a in \"$@\"; do echo \"$a\"; done >> " << (dir / "calls.txt")
           << "\necho --- >> " << (dir / "calls.txt") << "\nfor a in \"$@\"; do last=$a; done\n"
           << "ls \"$(dirname \"$last\")\"/bar.frames.tmp >> " << (dir / "calls.txt") << "\n"
           << "touch \"$last\"\n";
  }
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  PathGuard path(bin.string() + ":/usr/bin:/bin");
  EXPECT_EQ(find_ffmpeg(), (bin / "ffmpeg").string());
  const MovieReport r = make_movies(frames, (dir / "bar").string(), 10);
  EXPECT_EQ(r.written.size(), 3u);
  EXPECT_TRUE(r.notes.empty());
  const std::string calls = slurp(dir / "calls.txt");
  std::printf("%s", calls.c_str());
  EXPECT_NE(calls.find("-framerate\n10\n"), std::string::npos);
  EXPECT_NE(calls.find("scale=trunc(iw/2)*2:trunc(ih/2)*2\n"), std::string::npos);
  EXPECT_NE(calls.find("yuv420p\n" + (dir / "bar.mp4").string()), std::string::npos);
  EXPECT_NE(calls.find((dir / "bar.gif").string()), std::string::npos);
  EXPECT_NE(calls.find("000004.png"), std::string::npos);  // the frames were linked in order
  EXPECT_FALSE(fs::exists(dir / "bar.frames.tmp"));        // and the links removed
}
