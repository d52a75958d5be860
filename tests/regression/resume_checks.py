#!/usr/bin/python3
"""Did the resumed runs start from their checkpoints? (issue 28 §2) For the check_*.sh scripts.

A deterministic run restarted from t = 0 writes the same bytes as one resumed from its
checkpoint, so the bytes cannot tell; the run file's /provenance/resumed_from (the simulated
times it continued from, docs/output-format.md) can.

  resume_checks.py checkpoints FOLDER > LIST
      before the rerun: one line per checkpoint under FOLDER, "<run file> <its /checkpoint@time>"
      (the run file relative to FOLDER, the time exact)
  resume_checks.py verify FOLDER LIST
      after the rerun (one resume per run): every run file of LIST exists, its checkpoint is
      gone, and its /provenance/resumed_from is exactly [that time]; every other run file under FOLDER records
      no resume at all (it ran whole, or had finished before the interruption)
"""
import os
import sys

import h5py

SUFFIX = ".checkpoint.h5"


def files(folder, keep):
    for root, _, names in os.walk(folder):
        for name in sorted(names):
            if keep(name):
                yield os.path.relpath(os.path.join(root, name), folder)


def kind(path):
    with h5py.File(path, "r") as f:
        k = f.attrs.get("kind", b"")
        return k.decode() if isinstance(k, bytes) else str(k)


def resumed_from(path):
    with h5py.File(path, "r") as f:
        return [float(t) for t in f["provenance/resumed_from"][()]] if "provenance/resumed_from" in f else []


def checkpoints(folder):
    for rel in files(folder, lambda n: n.endswith(SUFFIX)):
        with h5py.File(os.path.join(folder, rel), "r") as f:
            time = float(f["checkpoint"].attrs["time"])
        print(rel[: -len(SUFFIX)], repr(time))


def verify(folder, listing):
    expected = {}
    with open(listing) as f:
        for line in f:
            rel, time = line.split()
            expected[rel] = float(time)
    problems = []
    for rel, time in expected.items():
        path = os.path.join(folder, rel)
        if not os.path.exists(path):
            problems.append(f"{rel}: not written by the rerun")
            continue
        if os.path.exists(path + SUFFIX):
            problems.append(f"{rel}: its checkpoint is still there")
        got = resumed_from(path)
        if got != [time]:
            problems.append(f"{rel}: resumed from {got}, its checkpoint was at t = {time!r} s")
    runs = [r for r in files(folder, lambda n: n.endswith(".h5") and not n.endswith(SUFFIX))
            if kind(os.path.join(folder, r)) == "saltation-run"]
    for rel in runs:
        if rel not in expected and resumed_from(os.path.join(folder, rel)):
            problems.append(f"{rel}: had no checkpoint, yet records a resume from "
                            f"{resumed_from(os.path.join(folder, rel))}")
    if problems:
        sys.exit("resume not from the checkpoint:\n  " + "\n  ".join(problems))
    print(f"{len(expected)} run(s) resumed from their checkpoints' times, "
          f"{len(runs) - len(expected)} other run file(s) record no resume")


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "checkpoints":
        checkpoints(sys.argv[2])
    elif len(sys.argv) == 4 and sys.argv[1] == "verify":
        verify(sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__)
