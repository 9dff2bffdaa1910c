#!/usr/bin/env python3
"""The live page of a run (`bubblebed run --live`) in headless Chromium.

A short run on a small bed writes RUN_DIR/live.html and, at every frame,
RUN_DIR/live_state.js. The test opens the page once, from disk (file://),
and drives Chromium over its DevTools protocol (on a pipe: the standard
library is enough). It pauses the run (SIGSTOP) whenever it compares the
page with the state, so that the state cannot move on meanwhile, and
checks that:

  (a) the page shows the frame the state names (the image has loaded:
      naturalWidth > 0) and draws both traces, every point of the state;
  (b) once the run has written a newer frame, the same page, never
      reloaded, shows it within a few seconds;
  (c) when the run ends, the page says it has finished, shows the last
      frame and stops loading the state; no script error on the way.

It leaves DIR/live_page.png, a screenshot of the page at the end.

  live_page.py --app BUILD/app/bubblebed [--dir DIR]
"""
import argparse
import base64
import fcntl
import json
import os
import pathlib
import select
import shutil
import signal
import subprocess
import sys
import time

SHOWS_NEW_FRAME_WITHIN = 6.0   # s: the page loads the state every 2 s
SETTLES_WITHIN = 15.0          # s: the first load, Chromium starting
VIEW = (1600, 900)             # px, a projector's shape

PAGE_PROBE = r"""JSON.stringify((() => {
  const body = document.body;
  const path = (img) => img.getAttribute("src") ? decodeURI(new URL(img.src).pathname) : "";
  return {
    state: body.getAttribute("data-state"),
    polls: Number(body.getAttribute("data-polls")),
    frames: [...document.querySelectorAll("#frames img")].map(
        (img) => ({ path: path(img), width: img.naturalWidth, complete: img.complete })),
    points: [...document.querySelectorAll("#traces svg")].map(
        (svg) => [...svg.querySelectorAll("polyline.curve")].reduce(
            (n, line) => n + line.points.numberOfItems, 0)),
    labels: [...document.querySelectorAll("#traces h2 .label")].map((h) => h.textContent),
    axes: [...document.querySelectorAll("#traces svg")].map(
        (svg) => [...svg.querySelectorAll("text")].map((t) => t.textContent)),
    clock: document.getElementById("clock").textContent,
    message: document.getElementById("message").textContent,
    mark: window.liveTestMark || null,
  };
})())"""


class Failure(Exception):
    pass


def check(condition, what):
    if not condition:
        raise Failure(what)


class Chromium:
    """Headless Chromium with one page, spoken to over --remote-debugging-pipe:
    JSON messages ended by a NUL byte, read by Chromium on its fd 3 and
    written on its fd 4."""

    def __init__(self, profile, log):
        to_r, to_w = os.pipe()
        from_r, from_w = os.pipe()
        # above 9, so that the shell's 3<& and 4>& cannot overwrite them
        to_r, from_w = (fcntl.fcntl(fd, fcntl.F_DUPFD, 10) for fd in (to_r, from_w))
        command = ["/usr/bin/chromium", "--headless", "--no-sandbox", "--disable-gpu",
                   "--remote-debugging-pipe", "--user-data-dir=" + str(profile),
                   "--no-first-run", "--disable-background-networking",
                   "--disable-component-update", "--disable-sync",
                   "--disable-background-timer-throttling", "--disable-renderer-backgrounding",
                   "--hide-scrollbars", "--window-size=%d,%d" % VIEW, "about:blank"]
        self.process = subprocess.Popen(
            ["/bin/bash", "-c", 'exec "$0" "$@" 3<&%d 4>&%d' % (to_r, from_w)] + command,
            pass_fds=(to_r, from_w), stdout=log, stderr=log)
        self.to, self.came = to_w, from_r
        self.buffer, self.events, self.next_id, self.session = b"", [], 0, None

    def _message(self, timeout):
        while b"\0" not in self.buffer:
            ready, _, _ = select.select([self.came], [], [], timeout)
            check(ready, "Chromium said nothing for %.0f s" % timeout)
            chunk = os.read(self.came, 1 << 16)
            check(chunk, "Chromium closed its pipe")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, timeout=10.0, **params):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params}
        if self.session and not method.startswith("Target."):
            message["sessionId"] = self.session
        os.write(self.to, json.dumps(message).encode() + b"\0")
        while True:
            reply = self._message(timeout)
            if reply.get("id") == self.next_id:
                check("error" not in reply, "%s: %s" % (method, reply.get("error")))
                return reply["result"]
            self.events.append(reply)

    def open(self, url):
        target = self.call("Target.createTarget", url="about:blank")["targetId"]
        self.session = self.call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]
        self.call("Runtime.enable")
        self.call("Page.enable")
        self.call("Emulation.setDeviceMetricsOverride", width=VIEW[0], height=VIEW[1],
                  deviceScaleFactor=1, mobile=False)
        self.call("Page.navigate", url=url)
        self.wait_event("Page.loadEventFired", SETTLES_WITHIN)

    def wait_event(self, method, timeout):
        end = time.monotonic() + timeout
        while not any(e.get("method") == method for e in self.events):
            check(time.monotonic() < end, "no %s within %.0f s" % (method, timeout))
            self.events.append(self._message(max(0.1, end - time.monotonic())))

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        check("exceptionDetails" not in result, "the probe failed: %s" % result)
        return result["result"].get("value")

    def script_errors(self):
        self.call("Runtime.evaluate", expression="0")  # collects the events that came meanwhile
        return [e for e in self.events if e.get("method") == "Runtime.exceptionThrown"
                or (e.get("method") == "Runtime.consoleAPICalled"
                    and e["params"].get("type") == "error")]

    def screenshot(self, path):
        data = self.call("Page.captureScreenshot", format="png")["data"]
        path.write_bytes(base64.b64decode(data))

    def close(self):
        try:
            self.call("Browser.close", timeout=5.0)
            self.process.wait(timeout=5.0)
        except (Failure, OSError, subprocess.TimeoutExpired):
            self.process.kill()
            self.process.wait()


def read_state(run_dir):
    """live_state.js as the page reads it, or None before the run writes it."""
    try:
        text = (run_dir / "live_state.js").read_text()
    except FileNotFoundError:
        return None
    return json.loads(text[text.index("{"):text.rindex("}") + 1])


def wait_for(what, predicate, timeout, step=0.05):
    """predicate() until it returns something true; that value."""
    end = time.monotonic() + timeout
    while True:
        value = predicate()
        if value:
            return value
        check(time.monotonic() < end, "not within %.0f s: %s" % (timeout, what))
        time.sleep(step)


def page_shows(browser, state):
    """The page's probe once it shows the frames of `state`, loaded, and every
    point of its traces; else None."""
    page = json.loads(browser.evaluate(PAGE_PROBE))
    frames_ok = len(page["frames"]) == len(state["frames"]) and all(
        shown["path"].endswith("/" + wanted) and shown["width"] > 0
        for shown, wanted in zip(page["frames"], state["frames"]))
    points = [len(t["points"]) // 2 for t in state["traces"]]
    return page if frames_ok and page["points"] == points else None


def run_args(app, dir):
    # the small bed of the app tests (100 particles, 2 cm wide), a frame every
    # 0.02 s of a 0.3 s run (about 0.1 s wall each), small frames, no movie
    return [app, "run", "--domain_width", "0.02", "--particle_count", "100", "--grid_nx", "4",
            "--threads", "1", "--pack_file", str(dir / "packed.bbck"), "--run_dir",
            str(dir / "run"), "--end_time", "0.3", "--frame_interval", "0.02",
            "--output_interval", "0", "--frame_width", "480", "--frame_height", "270",
            "--movie_fps", "0", "--live"]


def test(app, dir):
    started = time.monotonic()
    run_dir = dir / "run"
    log = open(dir / "log.txt", "w")
    run = subprocess.Popen(run_args(app, dir), stdout=log, stderr=subprocess.STDOUT)
    browser = None
    try:
        first = wait_for("a frame at t >= 0.04 s in live_state.js (traces of 40 rows)",
                         lambda: (s := read_state(run_dir)) and (s["time"] or 0) >= 0.04, 20.0)
        run.send_signal(signal.SIGSTOP)
        first = read_state(run_dir)
        check(first["state"] == "running", "the state of a run going on: %s" % first["state"])

        browser = Chromium(dir / "profile", log)
        browser.open((run_dir / "live.html").absolute().as_uri())
        page = wait_for("the page showing " + str(first["frames"]),
                        lambda: page_shows(browser, first), SETTLES_WITHIN, 0.2)
        check(page["state"] == "running", "the page's state: %s" % page["state"])
        check(min(page["points"]) > 10, "the traces' points: %s" % page["points"])
        check(page["labels"] == ["Bed height [cm]", "Pressure at 45 mm [Pa]"],
              "the traces' labels: %s" % page["labels"])
        check(all("time [s]" in texts and len(texts) > 4 for texts in page["axes"]),
              "each trace's axis, labelled, with numbers: %s" % page["axes"])
        browser.evaluate("window.liveTestMark = 'the page opened first'")
        print("(a) the page shows %s and %s trace points" % (first["frames"], page["points"]))

        run.send_signal(signal.SIGCONT)
        newer = wait_for("a newer frame in live_state.js",
                         lambda: (s := read_state(run_dir)) and s["frames"] != first["frames"],
                         10.0, 0.01)
        run.send_signal(signal.SIGSTOP)
        newer = read_state(run_dir)
        asked = time.monotonic()
        page = wait_for("the open page showing " + str(newer["frames"]),
                        lambda: page_shows(browser, newer), SHOWS_NEW_FRAME_WITHIN, 0.1)
        check(page["mark"] == "the page opened first", "the page was reloaded")
        check(page["clock"].startswith("t = %.3f s" % newer["time"]), "the clock: " + page["clock"])
        print("(b) the same page shows %s %.1f s after the run wrote it"
              % (newer["frames"], time.monotonic() - asked))

        run.send_signal(signal.SIGCONT)
        check(run.wait(timeout=30) == 0, "bubblebed run --live failed: see %s" % (dir / "log.txt"))
        last = read_state(run_dir)
        check(last["state"] == "finished", "the state at the end: %s" % last["state"])
        page = wait_for("the page saying the run has finished",
                        lambda: (p := page_shows(browser, last)) and p["state"] == "finished" and p,
                        SHOWS_NEW_FRAME_WITHIN, 0.1)
        check("has finished" in page["message"], "the page's message: " + page["message"])
        check(page["mark"] == "the page opened first", "the page was reloaded")
        polls = page["polls"]
        time.sleep(2.5)  # more than one period of its polling
        page = json.loads(browser.evaluate(PAGE_PROBE))
        check(page["polls"] == polls, "the page still loads the state after the end")
        errors = browser.script_errors()
        check(not errors, "script errors in the page: %s" % errors)
        browser.screenshot(dir / "live_page.png")
        print("(c) the page says: %s; %d loads of the state, none after the end"
              % (page["message"], polls))
    finally:
        if run.poll() is None:
            run.send_signal(signal.SIGCONT)
            run.kill()
            run.wait()
        if browser:
            browser.close()
        log.close()
    print("live page test: %.1f s wall" % (time.monotonic() - started))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--app", required=True, help="the bubblebed binary")
    parser.add_argument("--dir", default="live_page", help="the test's directory (emptied)")
    args = parser.parse_args()
    if not shutil.which("/usr/bin/chromium"):
        print("no /usr/bin/chromium: install it (scripts/install-deps.sh)")
        return 1
    dir = pathlib.Path(args.dir).absolute()
    shutil.rmtree(dir, ignore_errors=True)
    dir.mkdir(parents=True)
    try:
        test(args.app, dir)
    except Failure as e:
        print("FAILED: %s" % e)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
