#!/usr/bin/env python3
"""Renders `attache-cli batch --format json` output as the Markdown of Tables I/II, with the
paper's figures (scenes/paper_results.yaml) beside ours and, beyond `--format md`, where the
time goes: mean geometry (motion planning, roadmap included) and search seconds per run, and
CPU seconds when the runs come from tests/bench/integrated_cpu_runs.py.

    attache-cli batch scenes/tables/*.pddl --runs 10 --jobs 1 --format json --out tables.json
    python3 tests/bench/integrated_table.py tables.json [more.json ...] > table.md

Several JSON files are merged run by run (e.g. batches with different --seed), so a table can
be completed in pieces. Needs Python 3 with PyYAML (python3-yaml).
"""

import json
import os
import statistics
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def stem(path):
    return os.path.splitext(os.path.basename(path))[0] if path else ""


def paper_figure(paper, key, scene_key):
    if key in paper.get("tables", {}):
        mean, std = paper["tables"][key]
    elif key in paper.get("dexterity", {}):
        entry = paper["dexterity"][key]["with" if scene_key.endswith("board") else "without"]
        mean, std = entry
    else:
        return "—"
    return "%.2f ± %.2f" % (mean, std)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    with open(os.path.join(ROOT, "scenes", "paper_results.yaml")) as f:
        paper = yaml.safe_load(f)
    groups = {}
    for path in sys.argv[1:]:
        with open(path) as f:
            for run in json.load(f)["runs"]:
                groups.setdefault((run["problem"], run["scene"]), []).append(run)
    cpu = all("cpu_seconds" in r for runs in groups.values() for r in runs)
    print("| problem | scene | paper [s] | ours mean ± std [s] | median [s] | max [s] "
          + ("| CPU median [s] | CPU max [s] " if cpu else "")
          + "| solved+valid | invalid | geometry [s] | search [s] | module calls "
          "| geometric checks (failed) | peak [MB] |")
    print("|---|---|---|---|---|---|" + ("---|---|" if cpu else "") + "---|---|---|---|---|---|---|")
    for (problem, scene), runs in sorted(groups.items()):
        t = [r["seconds"] for r in runs]
        ok = sum(1 for r in runs if r["solved"] and r["valid"])
        invalid = sum(1 for r in runs if r["solved"] and not r["valid"])
        mean = statistics.mean(t)
        std = statistics.stdev(t) if len(t) > 1 else 0.0

        def avg(k):
            return statistics.mean(r[k] for r in runs)

        c = [r["cpu_seconds"] for r in runs] if cpu else []
        cpu_cols = "%.2f | %.2f | " % (statistics.median(c), max(c)) if cpu else ""
        print("| %s | %s | %s | %.2f ± %.2f | %.2f | %.2f | %s%d/%d | %d | %.2f | %.3f | %.0f "
              "| %.0f (%.0f) | %.1f |"
              % (stem(problem), stem(scene) or "(problem's)",
                 paper_figure(paper, stem(problem), stem(scene)), mean, std,
                 statistics.median(t), max(t), cpu_cols, ok, len(runs), invalid,
                 avg("geometry_seconds"),
                 avg("search_seconds"), avg("module_calls"), avg("geometric_checks"),
                 avg("failed_checks"), max(r["peak_mb"] for r in runs)))


if __name__ == "__main__":
    main()
