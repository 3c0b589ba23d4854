#!/usr/bin/env python3
"""The CLI is deterministic: the same input twice gives a byte-identical remeshed.obj and the
same stats.json once the timings (every key with "seconds" in its name) are removed.

    check_determinism.py QUADLAYOUT MESH OUTDIR [quadlayout run options...]

The two runs go to OUTDIR/first and OUTDIR/second; OUTDIR/first stays for the comparison with
the VTK pipeline (ComparePipelineWithCli).
"""
import json
import os
import shutil
import subprocess
import sys


def without_timings(value):
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if "seconds" not in k}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def main():
    quadlayout, mesh, outdir = sys.argv[1:4]
    options = sys.argv[4:]
    runs = []
    for name in ("first", "second"):
        directory = os.path.join(outdir, name)
        shutil.rmtree(directory, ignore_errors=True)
        run = subprocess.run([quadlayout, "run", mesh, "-o", directory, "--no-picture"] + options,
                             capture_output=True, text=True)
        if run.returncode != 0:
            print("FAILED: exit code %d\n%s" % (run.returncode, run.stderr))
            sys.exit(1)
        with open(os.path.join(directory, "remeshed.obj"), "rb") as f:
            obj = f.read()
        with open(os.path.join(directory, "stats.json")) as f:
            stats = json.load(f)
        runs.append((obj, stats))
    (obj1, stats1), (obj2, stats2) = runs
    if not obj1 or obj1 != obj2:
        print("FAILED: remeshed.obj differs between two runs (%d and %d bytes)"
              % (len(obj1), len(obj2)))
        sys.exit(1)
    if without_timings(stats1) != without_timings(stats2):
        a, b = without_timings(stats1), without_timings(stats2)
        diff = [k for k in set(a) | set(b) if a.get(k) != b.get(k)]
        print("FAILED: stats.json differs beyond timings in " + ", ".join(sorted(diff)))
        sys.exit(1)
    if stats1["status"] != "Optimal":
        print("FAILED: status %s; determinism is only promised for a proven optimum"
              % stats1["status"])
        sys.exit(1)
    print("identical: remeshed.obj (%d bytes), stats.json (%d keys without timings)"
          % (len(obj1), len(without_timings(stats1))))
    print("PASSED")


if __name__ == "__main__":
    main()
