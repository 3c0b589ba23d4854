"""Checks a `quadlayout run --remove-singularity-pairs` output with the team's independent checker
(quadcheck.py stats, DESIGN §9): the remeshed mesh is pure-quad, manifold and oriented, has the
input's Euler characteristic and boundary loops, and exactly 2 x removed_singularity_pairs fewer
singular vertices than the input, as stats.json says (output_singularities). Given the output
directory of the same run without removal, also that the removal added no element of scaled
Jacobian <= 0 (issue 16's acceptance; Verdict's count in both stats.json).

usage: check_pair_removal.py PYTHON QUADCHECK INPUT.obj RUN_DIRECTORY [RUN_WITHOUT_REMOVAL]"""
import json
import subprocess
import sys


def stats(python, quadcheck, mesh):
    text = subprocess.run([python, quadcheck, "stats", "--json", mesh], check=True,
                          capture_output=True, text=True).stdout
    return json.loads(text)


def main():
    python, quadcheck, input_mesh, directory = sys.argv[1:5]
    before = stats(python, quadcheck, input_mesh)
    after = stats(python, quadcheck, directory + "/remeshed.obj")
    with open(directory + "/stats.json") as f:
        run = json.load(f)
    removed = run["removed_singularity_pairs"]
    problems = []
    for key in ("pure_quad", "edge_manifold", "vertex_manifold", "consistently_oriented"):
        if not after[key]:
            problems.append("output is not " + key)
    for key in ("euler_characteristic", "boundary_loops"):
        if after[key] != before[key]:
            problems.append("%s %s != input's %s" % (key, after[key], before[key]))
    expected = before["singular_vertices"] - 2 * removed
    if after["singular_vertices"] != expected:
        problems.append("%d singular vertices, expected %d - 2 x %d = %d" % (
            after["singular_vertices"], before["singular_vertices"], removed, expected))
    if run["output_singularities"] != after["singular_vertices"]:
        problems.append("stats.json output_singularities %d != quadcheck's %d" % (
            run["output_singularities"], after["singular_vertices"]))
    if len(sys.argv) > 5:
        with open(sys.argv[5] + "/stats.json") as f:
            without = json.load(f)
        if without["removed_singularity_pairs"] != 0:
            problems.append("the run without removal removed pairs")
        inverted = run["element_quality"]["output"]["inverted"]
        inverted_without = without["element_quality"]["output"]["inverted"]
        if inverted > inverted_without:
            problems.append("%d elements of scaled Jacobian <= 0, %d without removal" % (
                inverted, inverted_without))
    if removed < 1 or run["removable_pairs"] < removed:
        problems.append("removed %d of %d candidate pairs" % (removed, run["removable_pairs"]))
    for problem in problems:
        print("FAIL: " + problem)
    print("RESULT: " + ("FAIL" if problems else "PASS") +
          " (%d pairs removed, singular vertices %d -> %d)" % (
              removed, before["singular_vertices"], after["singular_vertices"]))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
