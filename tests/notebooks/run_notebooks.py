#!/usr/bin/env python3
"""Executes every notebook of notebooks/ on a small sweep made here.

Makes one sweep per swept key the notebooks read (inlet_velocity,
kernel_lambda, coupling with pack_seed) on a small bed: 200 particles in a
bed 2.5 cm wide, runs of 0.3 s, so that the whole test takes well under a
minute on 2 cores. The runs are shorter than the steady part's start
(2 s), so the summaries' figures are NaN and the notebooks take each run's
second half instead: what is checked is that every cell runs, not the
physics. Each notebook's swept key is the KEY of its parameters cell; it
is executed headlessly with `jupyter nbconvert --to notebook --execute`,
BUBBLEBED_SWEEP pointing at the sweep of that key, into a temporary
directory. Fails when a notebook in the repository holds outputs, when no
sweep has its key, when a cell raises, or when it draws no figure.

  run_notebooks.py --app BUILD/app/bubblebed --jupyter /usr/bin/jupyter --source PROJECT_ROOT
                   [--work DIR]   (keeps the sweeps and the executed notebooks in DIR)
"""
import argparse
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

# One thread per run and two runs at a time: the two cores, without
# OpenMP's threads of two runs contending for them (on a busy machine a
# pack with every thread is ten times slower than with one).
CASE = """
[bed]
domain_width = 0.025
domain_height = 0.08
[particles]
particle_count = 200
[gas]
grid_nx = 5
grid_ny = 18
inlet_velocity = 1.2
[run]
end_time = 0.3
threads = 1
[output]
output_interval = 0.0
[frames]
frame_interval = 0.0
frame_view_height = 0.0
[measures]
probe_height = 0.01
"""

# The swept key of each sweep, first, and its axes: two points each, and two
# packings of each scheme, as the exercises' sweeps have.
SWEEPS = {
    "inlet_velocity": ["inlet_velocity=0.4,1.2"],
    "kernel_lambda": ["kernel_lambda=0.8,2.0"],
    "coupling": ["coupling=decoupled,coupled", "pack_seed=1,2"],
}


def run(command, **options):
    """Runs a command; on failure prints its output and exits with 1."""
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **options)
    if done.returncode != 0:
        print(done.stdout[-6000:])
        sys.exit(f"FAILED ({done.returncode}): {' '.join(map(str, command))}")
    return done.stdout


def check_clean(notebook):
    """A notebook of the repository must hold no outputs: they are made on use."""
    nb = json.loads(notebook.read_text())
    dirty = [k for k, c in enumerate(nb["cells"])
             if c["cell_type"] == "code" and (c.get("outputs") or c.get("execution_count") is not None)]
    return [f"{notebook.name}: cell {k} holds outputs (clear them before committing)" for k in dirty]


def notebook_key(notebook):
    """The swept key the notebook reads: KEY = "..." of its code."""
    nb = json.loads(notebook.read_text())
    for cell in nb["cells"]:
        found = re.search(r'^KEY = "(\w+)"', "".join(cell["source"]), re.MULTILINE)
        if cell["cell_type"] == "code" and found:
            return found.group(1)
    return None


def make_sweep(app, work, key, python):
    """The sweep of key in WORK/key, summarized; exits unless every run finished."""
    sweep_dir = work / key
    case = work / f"{key}.toml"
    case.write_text(CASE)
    axes = [a for axis in SWEEPS[key] for a in ("--sweep", axis)]
    run([app, "sweep", case, *axes, "--sweep_dir", sweep_dir, "--jobs", "2"])
    run([app, "summarize", sweep_dir])
    ended = python.read_sweep(sweep_dir).status
    if not (ended["outcome"] == "finished").all():
        sys.exit(f"FAILED: a run of {sweep_dir} did not finish:\n{ended.to_string()}")
    return sweep_dir


def execute(jupyter, notebook, sweep_dir, work):
    """Executes the notebook on sweep_dir into WORK/executed; returns its problems."""
    out = work / "executed"
    env = dict(os.environ, BUBBLEBED_SWEEP=str(sweep_dir), PYDEVD_DISABLE_FILE_VALIDATION="1",
               IPYTHONDIR=str(work / "ipython"), JUPYTER_RUNTIME_DIR=str(work / "runtime"))
    started = time.monotonic()
    done = subprocess.run([jupyter, "nbconvert", "--to", "notebook", "--execute", notebook,
                           "--output-dir", out, "--ExecutePreprocessor.timeout=120",
                           "--ExecutePreprocessor.kernel_name=python3"],
                          env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(f"{notebook.name} on {sweep_dir.name}: {time.monotonic() - started:.1f} s", flush=True)
    if done.returncode != 0:
        said = re.sub(r"\x1b\[[0-9;]*m", "", done.stdout)  # the traceback's colours
        return [f"{notebook.name}: a cell failed ({done.returncode}):\n{said[-6000:]}"]
    cells = json.loads((out / notebook.name).read_text())["cells"]
    outputs = [o for c in cells for o in c.get("outputs", [])]
    problems = [f"{notebook.name}: {o['ename']}: {o['evalue']}" for o in outputs if o["output_type"] == "error"]
    if not any("image/png" in o.get("data", {}) for o in outputs):
        problems.append(f"{notebook.name}: drew no figure")
    return problems


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--app", required=True, type=pathlib.Path)
    parser.add_argument("--jupyter", required=True, type=pathlib.Path)
    parser.add_argument("--source", required=True, type=pathlib.Path)
    parser.add_argument("--work", type=pathlib.Path,
                        help="where to make the sweeps, kept (default: a temporary directory, "
                             "removed when the test passes)")
    o = parser.parse_args()
    source = o.source.resolve()
    sys.path.insert(0, str(source / "python"))
    sys.dont_write_bytecode = True  # keeps python/ free of __pycache__
    import bubblebed_results

    notebooks = sorted((source / "notebooks").glob("*.ipynb"))
    problems = [p for nb in notebooks for p in check_clean(nb)]
    keys = {nb: notebook_key(nb) for nb in notebooks}
    problems += [f"{nb.name}: no small sweep of its key {k} (add one to SWEEPS)"
                 for nb, k in keys.items() if k not in SWEEPS]
    if not notebooks:
        problems.append(f"no notebook in {source / 'notebooks'}")
    if problems:
        sys.exit("FAILED:\n" + "\n".join(problems))
    work = o.work.resolve() if o.work else pathlib.Path(tempfile.mkdtemp(prefix="notebooks_"))
    work.mkdir(parents=True, exist_ok=True)
    started = time.monotonic()
    sweeps = {k: make_sweep(o.app, work, k, bubblebed_results) for k in sorted(set(keys.values()))}
    print(f"sweeps: {time.monotonic() - started:.1f} s", flush=True)
    for nb, key in keys.items():
        problems += execute(o.jupyter, nb, sweeps[key], work)
    print(f"notebooks: {len(notebooks)} executed, {len(problems)} problems, "
          f"{time.monotonic() - started:.1f} s in all")
    if problems:
        sys.exit(f"FAILED (the sweeps and notebooks kept in {work}):\n" + "\n".join(problems))
    if not o.work:
        shutil.rmtree(work)
    return 0


if __name__ == "__main__":
    sys.exit(main())
