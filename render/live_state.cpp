#include "render/live_state.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "solver/util/durable_file.hpp"

namespace bubblebed::render {
namespace {

// `s` as a JSON string.
std::string json_string(const std::string& s) {
  std::string q = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      q += '\\';
      q += ch;
    } else if (c < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", c);
      q += escape;
    } else {
      q += ch;
    }
  }
  return q + "\"";
}

// `v` by printf's `format`; a value that is not finite (a diverged run) as null.
void append_number(std::string& out, const char* format, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char text[32];
  std::snprintf(text, sizeof text, format, v);
  out += text;
}

void append_point(std::string& out, double t, double v) {
  if (out.back() != '[') out += ',';
  append_number(out, "%.7g", t);
  out += ',';
  append_number(out, "%.5g", v);
}

// The first n rows of (t, v) as [t0, v0, t1, v1, ...], scaled, at most
// kMostPoints points: beyond, the smallest and the largest value of each
// span of rows, in their order.
std::string points(const std::vector<double>& t, const std::vector<double>& v, std::size_t n,
                   double scale) {
  std::string out = "[";
  const std::size_t span = n <= kMostPoints ? 1 : (n + kMostPoints / 2 - 1) / (kMostPoints / 2);
  for (std::size_t first = 0; first < n; first += span) {
    const std::size_t last = std::min(n, first + span);
    std::size_t low = last, high = last;  // last: no number in the span
    for (std::size_t k = first; k < last; ++k) {
      if (std::isnan(v[k])) continue;
      if (low == last || v[k] < v[low]) low = k;
      if (high == last || v[k] > v[high]) high = k;
    }
    if (low == last) {
      append_point(out, t[first], v[first]);  // null: a gap in the curve
      continue;
    }
    append_point(out, t[std::min(low, high)], scale * v[std::min(low, high)]);
    if (low != high) append_point(out, t[std::max(low, high)], scale * v[std::max(low, high)]);
  }
  return out + "]";
}

double wall_clock_ms() {
  using namespace std::chrono;
  return static_cast<double>(
      duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count());
}

std::vector<std::string> columns_of(const LiveSetup& s) {
  std::vector<std::string> columns{s.time_column};
  for (const LiveTrace& t : s.traces) columns.push_back(t.column);
  return columns;
}

const char* name_of(LiveEnd end) {
  switch (end) {
    case LiveEnd::finished: return "finished";
    case LiveEnd::stopped: return "stopped";
    case LiveEnd::interrupted: return "interrupted";
    case LiveEnd::failed: return "failed";
  }
  return "failed";
}

}  // namespace

LiveState::LiveState(LiveSetup setup)
    : setup_(std::move(setup)), diagnostics_(setup_.diagnostics, columns_of(setup_)) {
  write(0.0);
}

void LiveState::frame_written(const std::vector<std::string>& files, double time) {
  frames_ = files;
  time_ = time;
  // s: the row of the frame's own instant, whose t_s diagnostics.csv prints
  // to 1e-6 s (rounded up by up to 5e-7 s)
  constexpr double kTimeTolerance = 1e-6;
  write(time + kTimeTolerance);
}

void LiveState::ended(LiveEnd end, const std::string& message) {
  state_ = name_of(end);
  message_ = message;
  write(HUGE_VAL);
}

void LiveState::write(double until) {
  diagnostics_.read(rows_);
  const std::vector<double>& t = rows_[0];
  const auto n = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), until) - t.begin());
  std::string js = "// the state of the run for live.html, rewritten as the run goes\n";
  js += "window.bubblebedLive = {\"run\": " + json_string(setup_.title) +
        ", \"state\": " + json_string(state_) + ", \"message\": " + json_string(message_) + ", \"time\": ";
  if (time_ < 0.0)
    js += "null";
  else
    append_number(js, "%.6g", time_);
  js += ", \"end_time\": ";
  append_number(js, "%.6g", setup_.end_time);
  js += ", \"written_ms\": ";
  append_number(js, "%.0f", wall_clock_ms());
  js += ",\n\"frames\": [";
  for (std::size_t k = 0; k < frames_.size(); ++k) js += (k ? ", " : "") + json_string(frames_[k]);
  js += "],\n\"traces\": [";
  for (std::size_t k = 0; k < setup_.traces.size(); ++k) {
    const LiveTrace& trace = setup_.traces[k];
    js += std::string(k ? ",\n" : "\n") + "{\"label\": " + json_string(trace.label) +
          ", \"unit\": " + json_string(trace.unit) + ", \"column\": " + json_string(trace.column) +
          ",\n \"points\": " + points(t, rows_[k + 1], n, trace.scale) + "}";
  }
  js += "]};\n";
  write_file_durably((std::filesystem::path(setup_.run_dir) / kLiveStateFile).string(), js,
                     "live state");
}

}  // namespace bubblebed::render
