// Animations (render/movie.hpp) from small generated PNG frames, read back
// by ffprobe and byte by byte: the mp4 is H.264 yuv420p of an even size
// with every frame and its index first (+faststart); the gif is at most
// kGifMaxWidth wide, every 2nd frame at half the rate, looping for ever;
// the ogv needs no ffmpeg; with no ffmpeg on PATH an mp4 or gif is refused
// by movie_tool_problem (the run's check at its start) and is a note, not
// a file, at the end.
#include <cstdio>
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

// `count` frames of w x h px: a dark bar moving to the right.
std::vector<std::string> make_frames(const fs::path& dir, int count, int w, int h) {
  std::vector<std::string> paths;
  for (int k = 0; k < count; ++k) {
    std::vector<std::uint8_t> rgb(3 * w * h, 255);
    for (int row = 0; row < h; ++row)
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
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// ffprobe's key=value lines for the first video stream of `file`.
std::string probe(const fs::path& file) {
  const std::string cmd = "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                          "stream=codec_name,pix_fmt,width,height,nb_read_frames -of "
                          "default=noprint_wrappers=1 '" + file.string() + "'";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  return out;
}

}  // namespace

TEST(Movie, Mp4IsH264Yuv420pOfEvenSizeWithEveryFrameAndItsIndexFirst) {
  ASSERT_NE(find_ffmpeg(), "") << "no ffmpeg on PATH (scripts/install-deps.sh installs it)";
  const auto dir = bubblebed::render::test::fresh_dir("movie_mp4");
  const auto frames = make_frames(dir, 7, 641, 361);  // odd: H.264 needs even
  const MovieReport r = make_movies(frames, (dir / "bar").string(), {MovieFormat::mp4}, 25);
  ASSERT_EQ(r.written, std::vector<std::string>{(dir / "bar.mp4").string()});
  EXPECT_TRUE(r.notes.empty());
  const std::string p = probe(dir / "bar.mp4");
  for (const char* fact : {"codec_name=h264\n", "pix_fmt=yuv420p\n", "width=640\n", "height=360\n",
                           "nb_read_frames=7\n"})
    EXPECT_NE(p.find(fact), std::string::npos) << fact << " not in\n" << p;
  // +faststart: the index (moov) before the frames (mdat)
  const std::string bytes = slurp(dir / "bar.mp4");
  ASSERT_NE(bytes.find("moov"), std::string::npos);
  EXPECT_LT(bytes.find("moov"), bytes.find("mdat"));
  EXPECT_FALSE(fs::exists(dir / "bar.mp4.frames.tmp"));  // the frame links removed
}

TEST(Movie, GifIsScaledDownHalfTheFramesAtHalfTheRateAndLoops) {
  ASSERT_NE(find_ffmpeg(), "") << "no ffmpeg on PATH (scripts/install-deps.sh installs it)";
  const auto dir = bubblebed::render::test::fresh_dir("movie_gif");
  const auto frames = make_frames(dir, 7, 960, 540);
  const MovieReport r = make_movies(frames, (dir / "bar").string(), {MovieFormat::gif}, 25);
  ASSERT_EQ(r.written, std::vector<std::string>{(dir / "bar.gif").string()});
  const std::string p = probe(dir / "bar.gif");
  // 960 x 540 -> 480 x 270; frames 0, 2, 4, 6
  for (const char* fact : {"codec_name=gif\n", "width=480\n", "height=270\n", "nb_read_frames=4\n"})
    EXPECT_NE(p.find(fact), std::string::npos) << fact << " not in\n" << p;
  const std::string gif = slurp(dir / "bar.gif");
  // the logical screen size, little-endian, after "GIF89a"
  ASSERT_GT(gif.size(), 10u);
  EXPECT_EQ(gif.substr(0, 6), "GIF89a");
  EXPECT_EQ(static_cast<unsigned char>(gif[6]) | static_cast<unsigned char>(gif[7]) << 8, 480);
  // the loop: the NETSCAPE2.0 application extension, sub-block 1, count 0 = for ever
  const std::size_t loop = gif.find("NETSCAPE2.0");
  ASSERT_NE(loop, std::string::npos);
  EXPECT_EQ(gif.substr(loop + 11, 4), std::string("\x03\x01\x00\x00", 4));
  // each frame's delay: 2 / 25 s = 8 hundredths (graphic control extensions)
  int delays = 0;
  for (std::size_t k = gif.find("\x21\xF9\x04"); k != std::string::npos && k + 6 < gif.size();
       k = gif.find("\x21\xF9\x04", k + 1), ++delays)
    EXPECT_EQ(static_cast<unsigned char>(gif[k + 4]) | static_cast<unsigned char>(gif[k + 5]) << 8,
              8);
  EXPECT_EQ(delays, 4);
  // small: under 1 byte per pixel shown (4 x 480 x 270)
  EXPECT_LT(gif.size(), 4u * 480 * 270);
}

TEST(Movie, AGifOfNarrowFramesKeepsTheirWidth) {
  ASSERT_NE(find_ffmpeg(), "") << "no ffmpeg on PATH (scripts/install-deps.sh installs it)";
  const auto dir = bubblebed::render::test::fresh_dir("movie_gif_narrow");
  const auto frames = make_frames(dir, 3, 160, 96);
  const MovieReport r = make_movies(frames, (dir / "bar").string(), {MovieFormat::gif}, 25);
  ASSERT_EQ(r.written.size(), 1u);
  const std::string p = probe(dir / "bar.gif");
  EXPECT_NE(p.find("width=160\nheight=96\n"), std::string::npos) << p;
}

TEST(Movie, OgvNeedsNoFfmpegAndAnMp4WithoutItIsANote) {
  const auto dir = bubblebed::render::test::fresh_dir("movie_ogv");
  const auto frames = make_frames(dir, 12, 160, 96);
  fs::create_directories(dir / "empty_bin");
  PathGuard path((dir / "empty_bin").string());
  ASSERT_EQ(find_ffmpeg(), "");
  const MovieReport r =
      make_movies(frames, (dir / "bar").string(), {MovieFormat::mp4, MovieFormat::ogv}, 12);
  ASSERT_EQ(r.written, std::vector<std::string>{(dir / "bar.ogv").string()});
  EXPECT_GT(fs::file_size(dir / "bar.ogv"), 1000u);
  const std::string ogv = slurp(dir / "bar.ogv");
  EXPECT_EQ(ogv.substr(0, 4), "OggS");
  EXPECT_NE(ogv.find("theora"), std::string::npos);  // a Theora stream header
  EXPECT_EQ(r.notes, std::vector<std::string>{"ffmpeg not found on PATH: no .mp4"});
  EXPECT_FALSE(fs::exists(dir / "bar.mp4"));
}

TEST(Movie, MissingFfmpegIsAProblemOnlyForMp4AndGif) {
  const std::string p = movie_tool_problem({MovieFormat::mp4, MovieFormat::gif}, "");
  for (const char* part : {"movie_formats", "mp4 and gif", "ffmpeg was not found on PATH",
                           "scripts/install-deps.sh", "movie_formats = ogv"})
    EXPECT_NE(p.find(part), std::string::npos) << part << " not in: " << p;
  EXPECT_NE(movie_tool_problem({MovieFormat::ogv, MovieFormat::gif}, "").find("asks for gif,"),
            std::string::npos);
  EXPECT_EQ(movie_tool_problem({MovieFormat::ogv}, ""), "");
  EXPECT_EQ(movie_tool_problem({MovieFormat::mp4, MovieFormat::gif}, "/usr/bin/ffmpeg"), "");
}

TEST(Movie, AnUnknownFormatIsRefusedListingTheValidOnes) {
  try {
    bubblebed::list_from_names(kMovieFormats, "movie_formats", "mp4, webm");
    FAIL() << "webm accepted";
  } catch (const bubblebed::UnknownNameError& e) {
    EXPECT_STREQ(e.what(), "movie_formats = \"webm\" is not one of mp4, gif or ogv");
  }
}
