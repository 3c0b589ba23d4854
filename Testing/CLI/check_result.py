"""The verdict of the CLI's check scripts (check_*.py beside it): each problem on a line of its
own, then "RESULT: PASS" or "RESULT: FAIL", which the tests match."""


def report(problems):
    """Prints `problems` and the verdict; returns the exit code (1 when there are problems)."""
    for p in problems:
        print("problem: " + p)
    print("RESULT: " + ("FAIL" if problems else "PASS"))
    return 1 if problems else 0
