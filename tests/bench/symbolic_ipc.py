#!/usr/bin/env python3
"""IPC benchmark table for the symbolic planner (docs/benchmarks.md, "Symbolic planner").

Runs tests/bench/symbolic-plan-bench (the planner library exactly as `attache-cli plan` calls it)
on every instance listed in ../shared/benchmarks/ipc/REFERENCE.md, one process per instance, so
our time is wall-clock including start-up, parsing and grounding like the reference's total;
optionally checks each plan with the independent validator (--validate), and prints a markdown table with our figures beside the reference's,
followed by the summary the issue's targets ask for (median ratio, worst ratio, solved counts).

  python3 tests/bench/symbolic_ipc.py --bench build/tests/bench/symbolic-plan-bench \
      --time-limit 100 --validate > /tmp/ipc.md

--domains restricts the run (comma-separated); --search passes a configuration through.
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_IPC = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "benchmarks", "ipc"))


def reference_rows(ipc):
    rows = []
    with open(os.path.join(ipc, "REFERENCE.md")) as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) < 8 or not cells[1].endswith(".pddl"):
                continue
            rows.append({
                "domain": cells[0], "problem": cells[1], "length": cells[2],
                "expanded": cells[3], "total": cells[6],
            })
    return rows


def parse_float(text):
    try:
        return float(text)
    except ValueError:
        return None


def run_instance(args, domain, problem):
    cmd = [args.bench, domain, problem, "--time-limit", str(args.time_limit)]
    if args.search:
        cmd += ["--search", args.search]
    if args.validate:
        cmd.append("--validate")
    t0 = time.monotonic()
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=args.time_limit + 60)
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    wall = time.monotonic() - t0
    # CPU time (user + system) of the run: on a shared, overloaded machine wall time mostly
    # measures the other processes.
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    result = {"exit": proc.returncode, "wall": wall, "cpu": cpu}
    try:
        result.update(json.loads(proc.stdout))
    except json.JSONDecodeError:
        result["error"] = (proc.stderr or proc.stdout).strip().splitlines()[-1:] or ["crash"]
    return result


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bench", required=True, help="path to symbolic-plan-bench (tests/bench)")
    ap.add_argument("--ipc", default=DEFAULT_IPC, help="benchmark folder (default: %(default)s)")
    ap.add_argument("--time-limit", type=float, default=100.0)
    ap.add_argument("--search", default="")
    ap.add_argument("--domains", default="", help="comma-separated subset")
    ap.add_argument("--validate", action="store_true", help="check every plan with the independent validator")
    args = ap.parse_args()

    load_before = os.getloadavg()
    wanted = set(d for d in args.domains.split(",") if d)
    rows = [r for r in reference_rows(args.ipc) if not wanted or r["domain"] in wanted]
    print("| domain | problem | ref length | ref expanded | ref total s | our length | our expanded "
          "| our wall s | our CPU s | ratio wall | ratio CPU | peak MB | valid |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    cpu_ratios, ratios, solved, ref_solved, we_only, ref_only, invalid = [], [], 0, 0, [], [], []
    restarted = []
    for r in rows:
        folder = os.path.join(args.ipc, r["domain"])
        res = run_instance(args, os.path.join(folder, "domain.pddl"), os.path.join(folder, r["problem"]))
        ref_total = parse_float(r["total"])
        ok = res.get("status") == "solved"
        if res.get("restarts"):
            restarted.append(r["domain"] + "/" + r["problem"] + (" (solved)" if ok else ""))
        solved += ok
        ref_solved += ref_total is not None
        if ok and ref_total is None:
            we_only.append(r["domain"] + "/" + r["problem"])
        if not ok and ref_total is not None:
            ref_only.append(r["domain"] + "/" + r["problem"])
        if ok:
            ours = res["wall"]
            ratio = ours / ref_total if ref_total else None
            cpu_ratio = res["cpu"] / ref_total if ref_total else None
            if ratio is not None:
                ratios.append((ratio, r["domain"] + "/" + r["problem"]))
                cpu_ratios.append((cpu_ratio, r["domain"] + "/" + r["problem"]))
            valid = res.get("valid")
            if valid is False:
                invalid.append(r["domain"] + "/" + r["problem"])
            cells = [str(res["length"]), str(res["expanded"]), "%.2f" % ours, "%.2f" % res["cpu"],
                     "%.2f" % ratio if ratio is not None else "—",
                     "%.2f" % cpu_ratio if cpu_ratio is not None else "—",
                     "%.0f" % (res["peak_memory_bytes"] / 2**20),
                     "—" if valid is None else ("yes" if valid else "NO")]
        else:
            why = res.get("status") or " ".join(res.get("error", ["?"]))
            cells = ["— (%s)" % why, "—", ">%.0f" % args.time_limit if why == "timeout" else "%.2f" % res["wall"],
                     "%.2f" % res["cpu"], "—", "—", "—", "—"]
        print("| " + " | ".join([r["domain"], r["problem"], r["length"], r["expanded"], r["total"]] + cells) + " |")
        sys.stdout.flush()
    print()
    print("Solved %d of %d (reference: %d)." % (solved, len(rows), ref_solved))
    for label, rs in (("wall", ratios), ("CPU", cpu_ratios)):
        if not rs:
            continue
        values = sorted(x for x, _ in rs)
        worst = max(rs)
        print("Ratio our %s time / reference total time over instances both solve: median %.2f, "
              "worst %.2f (%s), %d of %d above 5x." % (label, statistics.median(values), worst[0],
                                                       worst[1], sum(1 for x in values if x > 5),
                                                       len(values)))
    print("Solved by us only: %s." % (", ".join(we_only) or "none"))
    print("Solved by the reference only: %s." % (", ".join(ref_only) or "none"))
    print("Restarted after the first search's expansion budget: %s." % (", ".join(restarted) or "none"))
    print("Load average (1/5/15 min) at the start: %.2f %.2f %.2f; at the end: %.2f %.2f %.2f." %
          (load_before + os.getloadavg()))
    if args.validate:
        print("Plans rejected by the validator: %s." % (", ".join(invalid) or "none"))


if __name__ == "__main__":
    main()
