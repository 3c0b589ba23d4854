"""Checks that run's figures of the stages before the remesh describe the layout its remesh was
made from (issue 10's rounds: run tries several remesh candidates and restores the kept one's
stages and remesh instead of making them again, so a restore that put back one without the other
would write the figures of one candidate beside the mesh of another). The remesh carries the
layout's and the base complex's patch counts in its field data (DIR/remeshed.vtp, VTK XML, whose
one-tuple arrays name their value as RangeMin); stats.json has them from the matching and the base
complex stage (layout_patches, base_complex_patches). They must be equal.

usage: check_stages_agree.py DIR"""
import json
import re
import sys

from check_result import report

PAIRS = {"NumberOfLayoutPatches": "layout_patches",
         "NumberOfBaseComplexPatches": "base_complex_patches"}


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    directory = sys.argv[1]
    with open(directory + "/remeshed.vtp") as f:
        text = f.read()
    field_data = re.search(r"<FieldData>(.*?)</FieldData>", text, re.S)
    if not field_data:
        print("problem: remeshed.vtp has no field data")
        print("RESULT: FAIL")
        return 1
    with open(directory + "/stats.json") as f:
        stats = json.load(f)
    problems = []
    for array, key in PAIRS.items():
        m = re.search(r'Name="%s" NumberOfTuples="1"[^>]*RangeMin="([-0-9.e+]+)"' % array,
                      field_data.group(1))
        if not m:
            problems.append("remeshed.vtp has no one-tuple %s" % array)
            continue
        remesh, stage = float(m.group(1)), stats.get(key)
        print("%s: remesh %g, stats.json %s %s" % (array, remesh, key, stage))
        if stage is None or float(stage) != remesh:
            problems.append("%s %s in stats.json, the remesh was made from %g" % (key, stage, remesh))
    return report(problems)


if __name__ == "__main__":
    sys.exit(main())
