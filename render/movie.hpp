// render/movie.hpp: PNG frames -> the animations movie_formats names.
//
//   mp4  H.264, yuv420p, even size, +faststart: plays in slides and
//        browsers (ffmpeg)
//   gif  small and looping, for slides and web pages: at most 480 px wide,
//        every 2nd frame at half the rate (the same speed), one palette
//        (ffmpeg)
//   ogv  Ogg Theora through VTK's writer (no ffmpeg needed)
//
// mp4 and gif need an ffmpeg on PATH: the run checks that at its start
// (movie_tool_problem); a format that fails at the end is a note in the
// report. Frames must all have the size of the first.
#pragma once

#include <string>
#include <vector>

#include "solver/util/name_table.hpp"

namespace bubblebed::render {

enum class MovieFormat { mp4, gif, ogv };
// The formats by name (movie_formats; RUN_DIR/<scene>.<name>).
inline constexpr Named<MovieFormat> kMovieFormats[] = {
    {"mp4", MovieFormat::mp4}, {"gif", MovieFormat::gif}, {"ogv", MovieFormat::ogv}};

// The gif: at most this wide [px] (a slide's or a web page's column: gif
// compresses the moving particles poorly, and its bytes grow with the
// pixels), and every this many frames kept, played at movie_fps / kGifFrameStep so that it
// runs at the speed of the mp4 (25 fps -> 12.5 fps, a delay of exactly
// 8/100 s, the unit gif counts in).
inline constexpr int kGifMaxWidth = 480;
inline constexpr int kGifFrameStep = 2;

struct MovieReport {
  std::vector<std::string> written;  // the animation files made
  std::vector<std::string> notes;    // one line per format that failed
};

// Writes OUT_BASE.<format> for each of `formats`, at `frames_per_second`.
// A format that fails (or needs ffmpeg and finds none) is a note.
MovieReport make_movies(const std::vector<std::string>& frames, const std::string& out_base,
                        const std::vector<MovieFormat>& formats, int frames_per_second = 25);

// The ffmpeg on PATH, or "" when there is none.
std::string find_ffmpeg();

// Why `formats` cannot be made with `ffmpeg` (the path find_ffmpeg gave,
// "" = none), naming the option movie_formats and the remedies; "" when
// they can.
std::string movie_tool_problem(const std::vector<MovieFormat>& formats, const std::string& ffmpeg);

}  // namespace bubblebed::render
