"""Checks that a `quadlayout run` output's stats.json describes the INPUT mesh, as the team's
independent checker sees it (quadcheck.py stats), also when the layout was made on the mesh cut
open along its sharp features: the cut makes the cut's corners and ends boundary vertices, whose
singular count is the cut mesh's, not the input's (that one is reported as
cut_mesh_singularities).

usage: check_input_figures.py PYTHON QUADCHECK INPUT RUN_DIRECTORY"""
import json
import subprocess
import sys


def main():
    python, quadcheck, input_mesh, directory = sys.argv[1:5]
    text = subprocess.run([python, quadcheck, "stats", "--json", input_mesh], check=True,
                          capture_output=True, text=True).stdout
    reference = json.loads(text)
    with open(directory + "/stats.json") as f:
        run = json.load(f)
    by_valence = {}
    for key, count in reference["singular_histogram"].items():
        valence = key.split(":")[1]
        by_valence[valence] = by_valence.get(valence, 0) + count
    boundary = sum(n for k, n in reference["singular_histogram"].items()
                   if k.startswith("boundary"))
    expected = {
        "singularities": reference["singular_vertices"],
        "boundary_singularities": boundary,
        "interior_singularities": reference["singular_vertices"] - boundary,
        "singularities_by_valence": by_valence,
        "euler_characteristic": reference["euler_characteristic"],
        "boundary_loops": reference["boundary_loops"],
    }
    problems = ["%s %s, quadcheck says %s" % (key, run.get(key), value)
                for key, value in expected.items() if run.get(key) != value]
    if run.get("features_cut") and "cut_mesh_singularities" not in run:
        problems.append("the layout was made on the cut mesh but cut_mesh_singularities is missing")
    for problem in problems:
        print("FAIL: " + problem)
    print("RESULT: " + ("FAIL" if problems else "PASS") +
          " (%d singular vertices, features cut: %s)" % (
              reference["singular_vertices"], run.get("features_cut")))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
