#!/usr/bin/env python3
"""Seeded integrated-planning runs like `attache-cli batch`, one child at a time, that also
record each child's CPU time (user + system, from getrusage of the reaped child), because on a loaded machine the wall
clock `batch` reports says little about what one run costs on one core.

    python3 tests/bench/integrated_cpu_runs.py build/app/attache-cli --runs 2 --time-limit 60 \\
        [--scene S]... [--seed 1] [--no-informed] --out runs.json scenes/tables/*.pddl
    python3 tests/bench/integrated_table.py runs.json        # Markdown, paper beside ours

Output: {"runs": [...]} with batch's per-run keys plus "cpu_seconds" and "wall_seconds".
Each run is `attache-cli plan --problem P --seed S --json --threads 1 --time-limit T`
(geometric knowledge is attache-cli's default; `--no-informed` is passed on for the paper's
blind heuristic; `--informed` is kept for older commands and is the default).
"""

import argparse
import json
import os
import resource
import subprocess
import time


def run_one(cli, problem, scene, seed, time_limit, informed=True):
    cmd = [cli, "plan", "--problem", problem, "--seed", str(seed), "--json", "--threads", "1",
           "--time-limit", str(time_limit)]
    if scene:
        cmd += ["--scene", scene]
    if not informed:
        cmd += ["--no-informed"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    child = subprocess.run(cmd, capture_output=True)  # one child at a time
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    out, err = child.stdout, child.stderr
    r = {"problem": problem, "scene": scene or "", "seed": seed, "exit_code": child.returncode,
         "wall_seconds": wall, "cpu_seconds": cpu, "solved": False, "valid": False, "plan_length": 0, "seconds": wall,
         "search_seconds": 0.0, "geometry_seconds": 0.0, "module_calls": 0,
         "geometric_checks": 0, "failed_checks": 0, "peak_mb": 0.0, "error": ""}
    try:
        j = json.loads(out)
        s = j["stats"]
        r.update(solved=j.get("solved", False), valid=j.get("valid", False),
                 plan_length=len(j.get("plan", [])), seconds=s.get("total_seconds", wall),
                 search_seconds=s.get("search_seconds", 0.0),
                 geometry_seconds=s.get("geometry_seconds", 0.0),
                 roadmap_seconds=s.get("roadmap_seconds", 0.0),
                 validation_seconds=s.get("validation_seconds", 0.0),
                 module_calls=s.get("module_calls", 0),
                 geometric_checks=s.get("geometric_checks", 0),
                 failed_checks=s.get("failed_checks", 0),
                 peak_mb=s.get("peak_memory_bytes", 0) / 2**20)
    except (ValueError, KeyError):
        r["error"] = err.decode(errors="replace")[-400:]
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("cli")
    ap.add_argument("problems", nargs="+")
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--time-limit", type=float, default=60)
    ap.add_argument("--scene", action="append", default=[])
    ap.add_argument("--informed", dest="informed", action="store_true", default=True,
                    help="geometric knowledge in the heuristic (attache-cli's default)")
    ap.add_argument("--no-informed", dest="informed", action="store_false",
                    help="pass --no-informed (the paper's blind heuristic) to every run")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    runs = []
    for problem in a.problems:
        for scene in a.scene or [None]:
            for k in range(a.runs):
                runs.append(run_one(a.cli, problem, scene, a.seed + k, a.time_limit, a.informed))
                with open(a.out, "w") as f:  # rewritten after every run: partial results survive
                    json.dump({"runs": runs}, f, indent=1)
                r = runs[-1]
                print("%s %s seed %d: solved %s valid %s, %.1f s wall, %.1f s CPU"
                      % (problem, scene or "", r["seed"], r["solved"], r["valid"],
                         r["wall_seconds"], r["cpu_seconds"]), flush=True)


if __name__ == "__main__":
    main()
