// render/movie.hpp: PNG frames -> an animation.
//
// .ogv through VTK's Ogg Theora writer (always available); .mp4 (H.264,
// yuv420p) and .gif (palette of the frames) through ffmpeg when an ffmpeg
// executable is on PATH; otherwise the report says "ffmpeg not found: no
// .mp4/.gif". Frames must all have the size of the first.
#pragma once

#include <string>
#include <vector>

namespace bubblebed::render {

struct MovieReport {
  std::vector<std::string> written;  // the animation files made
  std::vector<std::string> notes;    // one line per format skipped or failed
};

// Writes OUT_BASE.ogv and, with ffmpeg, OUT_BASE.mp4 and OUT_BASE.gif.
MovieReport make_movies(const std::vector<std::string>& frames, const std::string& out_base,
                        int frames_per_second = 25);

// The ffmpeg on PATH, or "" when there is none.
std::string find_ffmpeg();

}  // namespace bubblebed::render
