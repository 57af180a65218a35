#!/usr/bin/env python3
"""When every failed test in a CTest JUnit file failed only by LeakSanitizer's tracer crashing at
exit (the sanitizer's own fault, .ci/sanitizers), print a ctest -R expression naming exactly those
tests and exit 0; else say why on stderr and exit 1."""
import re
import sys
import xml.etree.ElementTree as ET

TRACER = "Tracer caught signal"
FATAL = "LeakSanitizer has encountered a fatal error"
# Reports that mean the code under test is wrong: any of them rules the rerun out.
REAL = ("ERROR: AddressSanitizer", "ERROR: LeakSanitizer: detected", "runtime error:",
        "FAILED:", "test cases failed", "Traceback")


def main(path):
    failed = []
    for case in ET.parse(path).getroot().iter("testcase"):
        if case.find("failure") is None and case.find("error") is None:
            continue
        out = "".join(e.text or "" for e in case.iter("system-out"))
        failed.append((case.get("name"), out))
    if not failed:
        print("lsan_tracer_only: ctest failed but the JUnit file names no failed test", file=sys.stderr)
        return 1
    for name, out in failed:
        if TRACER not in out or FATAL not in out or any(r in out for r in REAL):
            print(f"lsan_tracer_only: {name} failed for a reason other than LeakSanitizer's tracer",
                  file=sys.stderr)
            return 1
    names = ", ".join(n for n, _ in failed)
    print(f"lsan_tracer_only: {names} failed only by LeakSanitizer's tracer crash; running again",
          file=sys.stderr)
    print("^(" + "|".join(re.escape(n) for n, _ in failed) + ")$")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
