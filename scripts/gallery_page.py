"""Writes the gallery page of the case library (docs/gallery/index.md) and
its media from finished runs: scripts/gallery.sh runs the scenes and calls
this with the work directory, the gallery directory and its scene list
("NAME CASE_FILE END_TIME" each).

Per scene: a poster animation (the last 4 s of its frames, small), its bed
height and pressure plots, its measured figures (python/bubblebed_results.py,
its run_figures) and the commands that made it.
"""
import math
import re
import subprocess
import sys
import tempfile
from pathlib import Path

sys.dont_write_bytecode = True
ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))
import bubblebed_results as br  # noqa: E402

POSTER_SECONDS = 4.0   # s, the last part of the run the poster shows
POSTER_STEP = 0.08     # s between the poster's frames, played at 12.5 per second
POSTER_WIDTH = 480     # px
PLOTS = ["bed_height.png", "relative_pressure.png", "bubble_sizes.png"]
# The default case file is written by `bubblebed case` from the key table:
# its header is the key table's, so its gallery entry is given here.
GENERATED = {
    "cases/vanwachem2001.toml": {
        "title": "The paper's bed: van Wachem et al. (2001) in 2D, as the paper simulates it",
        "shows": "4080 particles in a bed 9 cm wide, the default case: bubbles grow through "
                 "a bed of 10 cm, erupt two to five times a second, and the bed's surface "
                 "heaves by 4-5 cm; `bubblebed analyze` compares it with the experiment "
                 "(docs/validation.md).",
        "expected": "the experiment's bed height between 0.094 and 0.149 m, its pressure "
                    "at 45 mm swinging by 361 Pa at about 2.4 Hz; the model's bed sits higher "
                    "and moves less (docs/validation.md).",
    },
}


def header(case_file):
    """The case file's first sentence, its "What it shows" and "Expected"
    paragraphs, and its run_dir."""
    lines = []
    text_of_file = (ROOT / case_file).read_text()
    m = re.search(r'^run_dir\s*=\s*"([^"]+)"', text_of_file, re.M)
    run_dir = m.group(1) if m else "out/run"
    if case_file in GENERATED:
        return {**GENERATED[case_file], "run_dir": run_dir}
    for line in text_of_file.splitlines():
        if not line.startswith("#"):
            break
        lines.append(line[1:].strip())
    text = " ".join(l for l in lines if not l.startswith("bubblebed "))
    parts = {"title": text.split(". ")[0].rstrip(".")}
    for name, start, end in (("shows", "What it shows:", "Expected:"),
                             ("expected", "Expected:", "Run time:")):
        m = re.search(re.escape(start) + r"(.*?)" + re.escape(end), text)
        said = m.group(1).strip() if m else ""
        parts[name] = said[:1].upper() + said[1:]
    parts["run_dir"] = run_dir
    return parts


def frames_for_poster(run):
    frames = sorted((run.path / "frames").glob("combined_*.png"))
    if not frames:
        raise br.ResultsError(f"no frames in {run.path / 'frames'}: the scene needs frame_interval > 0")
    step = run.case["frame_interval"]
    every = max(1, round(POSTER_STEP / step))
    count = int(round(POSTER_SECONDS / step))
    return frames[-count::every]


def write_poster(run, out):
    """A looping gif of the run's last frames, through a palette of its own."""
    with tempfile.TemporaryDirectory() as tmp:
        for k, f in enumerate(frames_for_poster(run)):
            (Path(tmp) / f"f{k:04d}.png").symlink_to(f.resolve())
        scale = f"fps={1.0 / POSTER_STEP},scale={POSTER_WIDTH}:-2:flags=lanczos"
        subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-framerate", str(1.0 / POSTER_STEP),
                        "-i", str(Path(tmp) / "f%04d.png"), "-vf",
                        f"{scale},split[a][b];[a]palettegen=max_colors=64[p];[b][p]paletteuse",
                        "-loop", "0", str(out)], check=True)


def cost(run):
    """s of wall time per simulated second, from the run's summary.txt."""
    m = re.search(r"([0-9.]+) s wall per simulated second", run.summary)
    return float(m.group(1)) if m else math.nan


def figures(run):
    f = br.run_figures(run)
    packed = run.diagnostics["bed_height_p99_m"].iloc[0]
    return [
        ("bubble eruptions", f"{f['bubble_eruptions_per_s']:.1f} per second"),
        ("bubbles in the bed", f"{f['bubbles_per_census']:.1f} on average, "
                               f"{1e3 * f['bubble_diameter_m']:.0f} mm across"
         if f["bubbles_per_census"] > 0 else "none"),
        ("bed height", f"{1e3 * f['bed_height_mean_m']:.0f} mm on average (packed: "
                       f"{1e3 * packed:.0f} mm), range {1e3 * f['bed_height_range_m']:.0f} mm"),
        ("bed expansion", f"{f['bed_height_mean_m'] / packed:.2f} of the packed height"),
        ("bed pressure drop", f"{f['pressure_drop_over_weight']:.2f} of the weight"),
        ("cost", f"{cost(run):.1f} s of wall time per simulated second"),
    ]


def scene_section(name, case_file, end, run, media):
    parts = header(case_file)
    out = [f"## {parts['title']}", "", f"`{case_file}`", ""]
    if parts["shows"]:
        out += [parts["shows"], ""]
    out += [f"![{name}: the last {POSTER_SECONDS:.0f} s of the run]({name}/poster.gif)", ""]
    out += ["| measured, t = 2 s to the end | |", "| --- | --- |"]
    out += [f"| {k} | {v} |" for k, v in figures(run)]
    out += ["", "Expected: " + parts["expected"], ""]
    plots = [p for p in PLOTS if (run.path / p).is_file()]
    for p in plots:
        (media / p).write_bytes((run.path / p).read_bytes())
    out += [" ".join(f"![{p[:-4].replace('_', ' ')}]({name}/{p})" for p in plots), ""]
    out += ["```bash", f"bubblebed pack {case_file}",
            f"bubblebed run {case_file} --end_time {end}", f"bubblebed analyze {parts['run_dir']}",
            "```", ""]
    return out


def main(work, gallery, scenes):
    work, gallery = Path(work), Path(gallery)
    page = ["# Gallery", "",
            "The case library (`cases/`): each scene teaches one thing. Each entry shows the",
            "scene's last seconds, its measured figures and plots, and the commands that",
            "make it. `scripts/gallery.sh` makes this page again from runs of every scene",
            "(at least 6 s each). The figures are the means from t = 2 s to the end of one",
            "run (`run_figures` of `python/bubblebed_results.py`; the bed height's range is",
            "its lowest to its highest), one seed: a bed is chaotic, and another seed",
            "moves them within the spreads that the exercises' keys give. The cost is the",
            "run's own, on the machine and at the hour that made the page.", ""]
    shown = 0
    for scene in scenes:
        name, case_file, end = scene.split()
        if not (work / name / "summary.txt").is_file():
            print(f"gallery: {name} left out: no finished run in {work / name}", file=sys.stderr)
            continue
        run = br.read_run(work / name)
        media = gallery / name
        media.mkdir(parents=True, exist_ok=True)
        write_poster(run, media / "poster.gif")
        page += scene_section(name, case_file, end, run, media)
        shown += 1
    tmp = gallery / ".index.md.tmp"
    tmp.write_text("\n".join(page))
    tmp.replace(gallery / "index.md")
    print(f"gallery: wrote {gallery / 'index.md'} ({shown} scenes)")


if __name__ == "__main__":
    if len(sys.argv) < 4:
        sys.exit("usage: gallery_page.py WORK_DIR GALLERY_DIR 'NAME CASE_FILE END' ...")
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
