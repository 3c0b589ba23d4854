"""Checks run's choice between remesh candidates (issues 10 and 15): from what `quadlayout run
INPUT -o DIR` at its defaults printed on stderr (RUN_LOG), reads the candidates ("remesh candidate
NAME: ...; bounds missed by a factor F in all" or "every bound met", and "N feature edges glued"),
and recomputes the kept
remesh's grade from its stats.json: the factor by which it misses issue 10's element-quality bounds,
the product over the missed ones of figure / allowance (area p99/p1 against max(1.5 x the input's,
6), aspect p99 against max(1.25 x the input's, 2.5), the poor share against the input's + 0.2 %,
the count of scaled Jacobian <= 0 + 1 against the input's + 1). The run must have printed at least
--min-candidates candidates, and what it kept must grade no worse than the best of them (within
1 %, the printed factors having 3 digits).

usage: check_graded_choice.py RUN_LOG DIR [--min-candidates N]"""
import argparse
import json
import math
import re
import sys

from check_result import report


def factor(stats):
    """The factor by which the remesh of stats.json misses the bounds (1 when it meets them)."""
    quality = stats["element_quality"]
    out, inp = quality["output"], quality["input"]
    missed = []
    spread = out["area"]["p99"] / out["area"]["p1"]
    missed.append(spread / max(1.5 * inp["area"]["p99"] / inp["area"]["p1"], 6.0))
    missed.append(out["aspect_ratio"]["p99"] / max(1.25 * inp["aspect_ratio"]["p99"], 2.5))
    poor = out["poor"] / stats["remeshed_faces"]
    missed.append(poor / (inp["poor"] / stats["faces"] + 0.002))
    if out["inverted"] > 0:
        missed.append((out["inverted"] + 1) / (inp["inverted"] + 1))
    return math.prod(m for m in missed if m > 1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("log", help="what the run printed on stderr")
    parser.add_argument("directory", help="its output folder (stats.json)")
    parser.add_argument("--min-candidates", type=int, default=2)
    args = parser.parse_args()
    with open(args.log) as f:
        printed = f.read()
    candidates = []
    for line in printed.splitlines():
        m = re.match(r"quadlayout: remesh candidate (.*?): .*; (every bound met|bounds missed by a "
                     r"factor ([0-9.e+]+) in all), ([0-9]+) feature edges glued", line)
        if m:
            candidates.append((m.group(1), float(m.group(3)) if m.group(3) else 1.0,
                               int(m.group(4))))
    for name, f, edges in candidates:
        print("candidate %s: factor %g, %d feature edges glued" % (name, f, edges))
    with open(args.directory + "/stats.json") as f:
        kept = factor(json.load(f))
    print("kept: factor %g (recomputed from stats.json)" % kept)
    problems = []
    if len(candidates) < args.min_candidates:
        problems.append("%d candidates printed, expected at least %d" % (
            len(candidates), args.min_candidates))
    best = min((f for _, f, _ in candidates), default=kept)
    if kept > 1.01 * best:
        problems.append("kept a remesh of factor %g where a candidate had %g" % (kept, best))
    if candidates and not any(abs(kept - f) <= 0.01 * f for _, f, _ in candidates):
        problems.append("the kept remesh's factor %g is none of the candidates'" % kept)
    return report(problems)


if __name__ == "__main__":
    sys.exit(main())
