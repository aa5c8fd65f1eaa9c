#!/usr/bin/env python3
"""Fails CI when tests that must run did not: reads the JUnit file `ctest --output-junit`
wrote and requires, for each label given, at least one test that ran and passed and none
skipped (a missing cross compiler, QEMU or OMPL shows up as skipped or as no test at all).

    scripts/check-required-tests.py build/ctest-junit.xml ompl embedded

Exit code 0 when every label is present and none of its tests was skipped, 1 otherwise.
"""
import subprocess
import sys
import xml.etree.ElementTree as ET


def labels_of(build_dir, label):
    """Names of the tests ctest lists under a label."""
    out = subprocess.run(["ctest", "-N", "-L", label], cwd=build_dir, capture_output=True,
                         text=True, check=True).stdout
    names = set()
    for line in out.splitlines():
        line = line.strip()
        if line.startswith("Test") and ":" in line:
            names.add(line.split(":", 1)[1].strip())
    return names


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    junit, labels = argv[1], argv[2:]
    build_dir = junit.rsplit("/", 1)[0] if "/" in junit else "."
    cases = {}
    for case in ET.parse(junit).getroot().iter("testcase"):
        status = case.get("status", "run")
        if case.find("skipped") is not None:
            status = "skipped"
        elif case.find("failure") is not None or case.find("error") is not None:
            status = "failed"
        cases[case.get("name")] = status
    faults = []
    for label in labels:
        names = labels_of(build_dir, label)
        if not names:
            faults.append(f"no test has the label {label}")
        for name in sorted(names):
            status = cases.get(name, "absent")
            if status in ("skipped", "notrun", "disabled", "absent"):
                faults.append(f"{label}: {name} was {status}")
        print(f"required tests: {label}: {len(names)} tests")
    for f in faults:
        print("required tests: " + f, file=sys.stderr)
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
