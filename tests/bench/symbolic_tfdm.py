#!/usr/bin/env python3
"""TFD/M modular benchmark table for the symbolic planner (docs/pddl.md, "TFD/M's modular
benchmarks"; docs/benchmarks.md, "Symbolic planner").

Runs `attache-cli plan` once per instance of ../shared/benchmarks/tfd-modular (one process per
instance, --time-limit per instance), checks every plan with `attache-cli validate`, and prints
one markdown row per instance (status, steps, makespan, expansions, CPU and wall seconds) and a
summary per set. CPU time (user + system of the child) is what to compare on a loaded machine.

With --cpu-limit S each planner process also gets RLIMIT_CPU = S seconds (it is killed by
SIGXCPU when its own CPU time, user + system, reaches S): a budget that does not shrink when other
processes share the cores. Use it with a generous --time-limit (wall), e.g. --cpu-limit 30
--time-limit 600: the instance then has what a quiet machine gives in 30 s. Such a kill is
reported as "timeout (cpu)".

  nice -n 10 python3 tests/bench/symbolic_tfdm.py --cli build/app/attache-cli \\
      --modules build/tests/planner/modules --time-limit 30 [--sets transport-modules,...] \\
      [--problems p20,p24] [--search 'portfolio(novelty)']
"""
import argparse
import json
import os
import resource
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DIR = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "benchmarks",
                                            "tfd-modular"))
DOMAINS = {
    "modules-test": "domain-modules.pddl",
    "costtest": "domain_cost.pddl",
    "transport-modules": "domain.pddl",
    "crewplanning-modules": "domain-modules.pddl",
}


def run(cmd, timeout, cpu_limit=0.0):
    def limit():
        if cpu_limit > 0:
            soft = int(cpu_limit + 0.999)
            resource.setrlimit(resource.RLIMIT_CPU, (soft, soft + 1))
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout,
                          preexec_fn=limit if cpu_limit > 0 else None)
    wall = time.monotonic() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return proc, cpu, wall


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--modules", required=True)
    ap.add_argument("--dir", default=DEFAULT_DIR)
    ap.add_argument("--time-limit", type=float, default=30.0)
    ap.add_argument("--sets", default=",".join(DOMAINS))
    ap.add_argument("--problems", default="")
    ap.add_argument("--search", default="",
                    help="passed to attache-cli plan --search (default: its own, the portfolio)")
    ap.add_argument("--cpu-limit", type=float, default=0.0,
                    help="RLIMIT_CPU per planner process in seconds (0 = none)")
    args = ap.parse_args()
    wanted = set(p for p in args.problems.split(",") if p)
    print("Load average (1/5/15 min) at the start: %.2f %.2f %.2f" % os.getloadavg())
    print()
    print("| set | problem | status | steps | makespan | expanded | CPU s | wall s | valid | configuration |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    summary = []
    for name in args.sets.split(","):
        folder = os.path.join(args.dir, name)
        domain = os.path.join(folder, DOMAINS[name])
        problems = sorted(f for f in os.listdir(folder)
                          if f.startswith("p") and f.endswith(".pddl") and f != DOMAINS[name])
        solved = valid = 0
        cpu_solved = 0.0
        for prob in problems:
            if wanted and prob[:-5] not in wanted:
                continue
            path = os.path.join(folder, prob)
            proc, cpu, wall = run([args.cli, "plan", domain, path, "--module-path", args.modules,
                                   "--time-limit", str(args.time_limit), "--json"] +
                                  (["--search", args.search] if args.search else []),
                                  args.time_limit + 60, args.cpu_limit)
            try:
                j = json.loads(proc.stdout)
            except ValueError:
                if args.cpu_limit > 0 and proc.returncode == -signal.SIGXCPU:
                    j = {"status": "timeout (cpu)"}
                else:
                    j = {"status": "error %d" % proc.returncode}
            status = j.get("status", "?")
            ok = ""
            if status == "solved":
                solved += 1
                cpu_solved += cpu
                with tempfile.NamedTemporaryFile("w", suffix=".plan", delete=False) as f:
                    f.write(j.get("plan_text", ""))
                    plan_file = f.name
                v, _, _ = run([args.cli, "validate", domain, path, plan_file, "--module-path",
                               args.modules], 120)
                os.unlink(plan_file)
                ok = "yes" if v.returncode == 0 else "NO: " + v.stdout.strip()[:80]
                valid += v.returncode == 0
            st = j.get("statistics", {})
            print("| %s | %s | %s | %s | %s | %s | %.2f | %.2f | %s | %s |" % (
                name, prob[:-5], status, j.get("length", ""),
                "%.0f" % j["makespan"] if status == "solved" else "",
                st.get("expanded", ""), cpu, wall, ok, j.get("algorithm", "")))
            sys.stdout.flush()
        summary.append((name, solved, valid, cpu_solved))
    print()
    for name, solved, valid, cpu in summary:
        print("%s: %d solved, %d valid, CPU on solved %.1f s" % (name, solved, valid, cpu))
    print("Load average (1/5/15 min) at the end: %.2f %.2f %.2f" % os.getloadavg())


if __name__ == "__main__":
    main()
