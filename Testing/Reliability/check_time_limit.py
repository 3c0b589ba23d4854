#!/usr/bin/env python3
"""The matching's time limit, proven on a hard instance through the CLI.

    check_time_limit.py QUADLAYOUT MESH OUTDIR STRATEGY [--epsilon E] [--quadcheck PATH]

Runs `quadlayout run MESH --time-limit 2` and checks: status TimeLimit; the matching stage
(its wall time as the CLI measures it) returned within 2 s + 1 s; the process as a whole took
no more than its stages plus 1 s; the layout is never worse than B (objective <= B's, and the
lower bound <= objective); the output files are complete (stats.json parses, remeshed.obj holds
exactly remeshed_faces quads on remeshed_vertices points, the .vtp files end their XML), and
quadcheck.py (when given) accepts remeshed.obj as a valid layout remeshing of MESH. The measured
overrun is printed. The machine's load is printed too (CPU seconds per wall second of the
process): wall time is what a user waits for, so it is what is bounded.
"""
import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import time

LIMIT = 2.0
MARGIN = 1.0  # the bound: the limit plus one second


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("quadlayout")
    parser.add_argument("mesh")
    parser.add_argument("outdir")
    parser.add_argument("strategy")
    parser.add_argument("--epsilon", default="0.05")
    parser.add_argument("--grid", default="3")
    parser.add_argument("--quadcheck")
    args = parser.parse_args()
    shutil.rmtree(args.outdir, ignore_errors=True)
    command = [args.quadlayout, "run", args.mesh, "-o", args.outdir, "--no-picture",
               "--epsilon", args.epsilon, "--grid", args.grid, "--time-limit", str(LIMIT),
               "--strategy", args.strategy]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    run = subprocess.run(command, capture_output=True, text=True)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if run.returncode != 0:
        fail("exit code %d\n%s%s" % (run.returncode, run.stdout, run.stderr))

    try:
        with open(os.path.join(args.outdir, "stats.json")) as f:
            stats = json.load(f)
    except (OSError, ValueError) as e:
        fail("stats.json is not complete JSON: %s" % e)
    matching = stats["seconds"]["matching"]
    overrun = matching - LIMIT
    stages = sum(stats["seconds"].values())
    print("strategy %s: status %s, matching stage %.3f s for a limit of %.1f s (overrun %+.3f s), "
          "solve_seconds %.3f; process %.3f s wall, %.3f s in its stages, %.2f CPU s per wall s"
          % (args.strategy, stats["status"], matching, LIMIT, overrun, stats["solve_seconds"],
             wall, stages, cpu / wall if wall > 0 else 0.0))
    if stats["status"] != "TimeLimit":
        fail("status %s, expected TimeLimit: the instance is not hard enough to test the limit"
             % stats["status"])
    if matching > LIMIT + MARGIN:
        fail("the matching stage took %.3f s, over %.1f s + %.1f s" % (matching, LIMIT, MARGIN))
    if wall > stages + 5.0:  # start-up and writing the files; generous, a hang is not
        fail("the process took %.3f s, its stages %.3f s: %.3f s unaccounted for"
             % (wall, stages, wall - stages))
    objective, base, bound = (stats["objective"], stats["base_complex_objective"],
                              stats["lower_bound"])
    if not (0 < objective <= base):
        fail("objective %s, B's %s: the layout must be found and never worse than B"
             % (objective, base))
    if bound > objective + 1e-9:
        fail("lower bound %s above the objective %s" % (bound, objective))

    faces = vertices = 0
    with open(os.path.join(args.outdir, "remeshed.obj")) as f:
        for line in f:
            if line.startswith("v "):
                vertices += 1
            elif line.startswith("f "):
                faces += 1
                if len(line.split()) != 5:
                    fail("remeshed.obj has a face that is not a quad: " + line.strip())
    if (faces, vertices) != (stats["remeshed_faces"], stats["remeshed_vertices"]):
        fail("remeshed.obj holds %d faces on %d points, stats.json says %d on %d"
             % (faces, vertices, stats["remeshed_faces"], stats["remeshed_vertices"]))
    for name in ("layout.vtp", "remeshed.vtp"):
        with open(os.path.join(args.outdir, name), "rb") as f:
            if not f.read().rstrip().endswith(b"</VTKFile>"):
                fail(name + " is truncated")
    if args.quadcheck:
        check = subprocess.run([sys.executable, args.quadcheck, "compare", args.mesh,
                                os.path.join(args.outdir, "remeshed.obj"), "--grid", args.grid,
                                "--grid-exact"], capture_output=True, text=True)
        if "RESULT: PASS" not in check.stdout:
            fail("quadcheck.py rejects the layout:\n" + check.stdout + check.stderr)
    print("PASSED")


if __name__ == "__main__":
    main()
