#include "report/live_page.hpp"

#include <filesystem>

#include "solver/util/durable_file.hpp"

namespace bubblebed {
namespace {

// Sized for a projector: the text scales with the window's width, the page
// fills the window without scrolling, the frame on the left, the traces
// stacked on the right.
constexpr const char* kStyle = R"(
:root { --ink: #1b1f24; --muted: #56606b; --line: #d5dae0; --accent: #1f5fa8; }
html { font-size: clamp(14px, 1.25vw, 48px); }
* { box-sizing: border-box; }
body { margin: 0; height: 100vh; display: grid; grid-template-rows: auto minmax(0, 1fr) auto;
       font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; color: var(--ink); background: #fff; }
header { display: flex; align-items: center; gap: 1.4rem; padding: 0.6rem 1.2rem;
         border-bottom: 2px solid var(--line); }
h1 { font-size: 1.6rem; margin: 0; font-weight: 600; white-space: nowrap; overflow: hidden;
     text-overflow: ellipsis; }
h1 #run { color: var(--muted); font-weight: normal; }
#clock { margin-left: auto; font-size: 2.2rem; font-variant-numeric: tabular-nums; white-space: nowrap; }
#clock small { font-size: 1.1rem; color: var(--muted); }
#progress { flex: 0 0 9rem; height: 0.9rem; background: #e8ebef; border-radius: 0.45rem; overflow: hidden; }
#progress div { height: 100%; width: 0; background: var(--accent); }
#badge { font-size: 1.15rem; padding: 0.25rem 0.9rem; border-radius: 1rem; background: #e8ebef;
         white-space: nowrap; }
body[data-state="running"] #badge { background: #d7f0df; color: #14532d; }
body[data-state="finished"] #badge { background: #dbe7f7; color: #123a6b; }
body[data-state="stopped"] #badge, body[data-state="failed"] #badge { background: #fbdcdc; color: #7a1212; }
body[data-state="interrupted"] #badge { background: #fdf0c8; color: #6b4a00; }
main { display: grid; grid-template-columns: minmax(0, 60fr) minmax(0, 40fr); gap: 1.2rem;
       padding: 0.8rem 1.2rem; min-height: 0; }
#frames { display: flex; flex-direction: column; gap: 0.5rem; justify-content: center; min-height: 0; }
#frames img { flex: 1 1 0; min-height: 0; width: 100%; object-fit: contain; }
#no-frame { margin: auto; font-size: 1.5rem; color: var(--muted); text-align: center; }
#no-frame[hidden] { display: none; }
#traces { display: flex; flex-direction: column; gap: 1rem; min-height: 0; }
.trace { flex: 1 1 0; display: flex; flex-direction: column; min-height: 0; }
.trace h2 { display: flex; font-size: 1.3rem; margin: 0 0 0.3rem; font-weight: 600; }
.trace h2 .now { margin-left: auto; font-variant-numeric: tabular-nums; color: var(--muted); font-weight: normal; }
.trace svg { flex: 1 1 0; width: 100%; min-height: 0; }
svg text { font-size: 1rem; fill: var(--ink); }
svg .grid { stroke: #e4e8ec; stroke-width: 1; }
svg .axis { stroke: #3a3f45; stroke-width: 1.5; fill: none; }
svg .curve { fill: none; stroke-width: 2.5; stroke-linejoin: round; }
footer { padding: 0.45rem 1.2rem; font-size: 1.15rem; color: var(--muted); border-top: 1px solid var(--line); }
)";

constexpr const char* kBody = R"(
<header>
  <h1>bubblebed live <span id="run"></span></h1>
  <div id="clock">t = &ndash;</div>
  <div id="progress"><div></div></div>
  <div id="badge">waiting</div>
</header>
<main>
  <div id="frames"><p id="no-frame">No frame yet.</p></div>
  <div id="traces"></div>
</main>
<footer id="message">Waiting for the run.</footer>
)";

// Loads live_state.js again every 2 s until the run has ended; draws what
// it holds (render/live_state.hpp says what that is).
constexpr const char* kScript = R"(
"use strict";
(function () {
  var kPollMs = 2000, kQuietMs = 60000;
  var body = document.body, polls = 0, latest = null, shownFrames = "", shownWritten = -1;
  var colours = ["#1f5fa8", "#b8460b", "#2f7d32", "#6a3d9a"];
  var badges = { waiting: "waiting", running: "running", finished: "finished",
                 stopped: "stopped by a guard", interrupted: "interrupted", failed: "failed" };
  function byId(id) { return document.getElementById(id); }
  function say(text) { byId("message").textContent = text; }
  function setState(state) {
    body.setAttribute("data-state", state);
    byId("badge").textContent = badges[state] || state;
  }
  function clockText(d) { return d.toLocaleTimeString([], { hour12: false }); }
  function seconds(t) { return t === null ? "\u2013" : t.toFixed(t < 10 ? 3 : 2); }

  // Numbers between lo and hi at a step of 1, 2 or 5 times a power of ten.
  function ticks(lo, hi, most) {
    var raw = (hi - lo) / most, power = Math.pow(10, Math.floor(Math.log10(raw)));
    var step = [1, 2, 5, 10].map(function (m) { return m * power; })
                            .filter(function (s) { return s >= raw; })[0];
    var digits = Math.max(0, -Math.floor(Math.log10(step) + 1e-9)), values = [];
    for (var v = Math.ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
      values.push(v);
    return { values: values, digits: digits };
  }

  // The value range of a trace's points [t0, v0, t1, v1, ...], padded.
  function valueRange(points) {
    var lo = Infinity, hi = -Infinity;
    for (var k = 1; k < points.length; k += 2)
      if (points[k] !== null) { lo = Math.min(lo, points[k]); hi = Math.max(hi, points[k]); }
    if (lo > hi) return null;
    var pad = hi > lo ? 0.08 * (hi - lo) : Math.max(1e-3, 0.05 * Math.abs(hi));
    return [lo - pad, hi + pad];
  }

  function chart(k, trace) {
    var box = byId("trace-" + k);
    if (box) return box;
    box = document.createElement("div");
    box.className = "trace";
    box.id = "trace-" + k;
    box.innerHTML = "<h2><span class=\"label\"></span><span class=\"now\"></span></h2>" +
                    "<svg role=\"img\"></svg>";
    box.querySelector(".label").textContent = trace.label + " [" + trace.unit + "]";
    byId("traces").appendChild(box);
    return box;
  }

  function drawTrace(k, trace, t0, t1) {
    var box = chart(k, trace), svg = box.querySelector("svg");
    var w = svg.clientWidth, h = svg.clientHeight, p = trace.points;
    var range = valueRange(p);
    if (!w || !h || !range) { svg.innerHTML = ""; return; }
    var rem = parseFloat(getComputedStyle(document.documentElement).fontSize);
    var left = 4.6 * rem, right = w - 1.2 * rem, top = 0.7 * rem, bottom = h - 2.9 * rem;
    function x(t) { return left + (t - t0) / (t1 - t0) * (right - left); }
    function y(v) { return bottom - (v - range[0]) / (range[1] - range[0]) * (bottom - top); }
    var parts = [], yt = ticks(range[0], range[1], Math.max(2, Math.floor((bottom - top) / (2.2 * rem))));
    var xt = ticks(t0, t1, Math.max(2, Math.floor((right - left) / (5 * rem))));
    yt.values.forEach(function (v) {
      parts.push("<line class=\"grid\" x1=\"" + left + "\" x2=\"" + right + "\" y1=\"" + y(v) +
                 "\" y2=\"" + y(v) + "\"/><text x=\"" + (left - 0.5 * rem) + "\" y=\"" + y(v) +
                 "\" text-anchor=\"end\" dominant-baseline=\"middle\">" + v.toFixed(yt.digits) + "</text>");
    });
    xt.values.forEach(function (t) {
      parts.push("<line class=\"grid\" x1=\"" + x(t) + "\" x2=\"" + x(t) + "\" y1=\"" + top +
                 "\" y2=\"" + bottom + "\"/><text x=\"" + x(t) + "\" y=\"" + (bottom + 1.2 * rem) +
                 "\" text-anchor=\"middle\">" + t.toFixed(xt.digits) + "</text>");
    });
    parts.push("<polyline class=\"axis\" points=\"" + left + "," + top + " " + left + "," + bottom +
               " " + right + "," + bottom + "\"/><text x=\"" + (left + right) / 2 + "\" y=\"" +
               (h - 0.25 * rem) + "\" text-anchor=\"middle\">time [s]</text>");
    var line = [], last = null, colour = colours[k % colours.length];
    function flush() {
      if (line.length > 0)
        parts.push("<polyline class=\"curve\" stroke=\"" + colour + "\" points=\"" + line.join(" ") + "\"/>");
      line = [];
    }
    for (var j = 0; j + 1 < p.length; j += 2) {
      if (p[j + 1] === null) { flush(); continue; }
      line.push(x(p[j]).toFixed(1) + "," + y(p[j + 1]).toFixed(1));
      last = [p[j], p[j + 1]];
    }
    flush();
    if (last)
      parts.push("<circle r=\"" + 0.3 * rem + "\" fill=\"" + colour + "\" cx=\"" + x(last[0]) +
                 "\" cy=\"" + y(last[1]) + "\"/>");
    svg.innerHTML = parts.join("");
    box.querySelector(".now").textContent =
        last ? last[1].toFixed(yt.digits + 1) + " " + trace.unit : "";
  }

  function drawTraces(s) {
    var t0 = Infinity, t1 = s.end_time;
    s.traces.forEach(function (trace) {
      if (trace.points.length) {
        t0 = Math.min(t0, trace.points[0]);
        t1 = Math.max(t1, trace.points[trace.points.length - 2]);
      }
    });
    if (!(t0 < t1)) t0 = 0;
    s.traces.forEach(function (trace, k) { drawTrace(k, trace, t0, t1); });
  }

  // A frame replaces the one shown once it has loaded (no blank between).
  function showFrames(files, stamp) {
    var key = files.join("|");
    if (key === shownFrames) return;
    shownFrames = key;
    var box = byId("frames"), images = box.getElementsByTagName("img");
    byId("no-frame").hidden = files.length > 0;
    while (images.length > files.length) box.removeChild(images[images.length - 1]);
    files.forEach(function (file, k) {
      var img = images[k];
      if (!img) { img = document.createElement("img"); box.appendChild(img); }
      var next = new Image();
      next.onload = function () {
        if (img.getAttribute("data-want") !== next.src) return;  // a newer frame is on its way
        img.src = next.src;
        img.alt = "the frame " + file;
      };
      next.onerror = function () { say("Cannot load " + file + ": keep this page in its run directory."); };
      next.src = encodeURI(file) + "?at=" + stamp;
      img.setAttribute("data-want", next.src);
    });
  }

  function showNews(s) {
    var now = Date.now(), written = new Date(s.written_ms);
    if (s.state !== "running") say(s.message);
    else if (now - s.written_ms > kQuietMs)
      say("No new frame since " + clockText(written) + " (" + Math.round((now - s.written_ms) / 60000) +
          " min ago): is the run still going?");
    else say("Refreshes every " + kPollMs / 1000 + " s; the last frame came at " + clockText(written) + ".");
  }

  function show(s) {
    latest = s;
    setState(s.state);
    showNews(s);
    if (s.written_ms === shownWritten) return;
    shownWritten = s.written_ms;
    byId("run").textContent = s.run;
    document.title = "bubblebed live: " + s.run;
    byId("clock").innerHTML = "t = " + seconds(s.time) + " s <small>of " + s.end_time + " s</small>";
    byId("progress").firstChild.style.width =
        Math.min(100, 100 * (s.time === null ? 0 : s.time) / s.end_time) + "%";
    showFrames(s.frames, s.written_ms);
    drawTraces(s);
  }

  function next() { if (!latest || latest.state === "running") setTimeout(poll, kPollMs); }

  function poll() {
    var script = document.createElement("script");
    body.setAttribute("data-polls", ++polls);
    script.src = "live_state.js?poll=" + polls;
    script.onload = function () { script.remove(); if (window.bubblebedLive) show(window.bubblebedLive); next(); };
    script.onerror = function () {
      script.remove();
      if (!latest) say("Waiting for the run: no live_state.js beside this page yet.");
      next();
    };
    document.head.appendChild(script);
  }

  window.addEventListener("resize", function () { if (latest) drawTraces(latest); });
  setState("waiting");
  poll();
})();
)";

}  // namespace

std::string live_page_html() {
  return std::string("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n") +
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<title>bubblebed live</title>\n<style>" + kStyle + "</style>\n</head>\n<body>" + kBody +
         "<script>" + kScript + "</script>\n</body>\n</html>\n";
}

std::string write_live_page(const std::string& run_dir) {
  const std::string path = (std::filesystem::path(run_dir) / kLivePageFile).string();
  write_file_durably(path, live_page_html(), "live page");
  return path;
}

}  // namespace bubblebed
