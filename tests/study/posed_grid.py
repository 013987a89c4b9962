#!/usr/bin/env python3
"""The study behind rig_weight_params (core/skin/weight_params.h): the weight constants on
RigStudio's own skeleton, chosen on the posed-deformation test. Runs PosedDeformation once per
setting of a grid (RS_WEIGHTS), counts per character the poses over their bound and the bad
triangles, and chooses: the most poses within their bound, then the fewest bad triangles. Then
the same with each character left out in turn (leave-one-out), and how that character fares.
Not a test: run it when changing the weights (about 5 s per setting).

    python3 tests/study/posed_grid.py build/tests/core_tests [LOG_DIR]
"""
import itertools
import os
import re
import subprocess
import sys

HEATS = [2, 2.5, 3, 3.5, 4, 5]
BIASES = [0.55, 0.7, 0.8, 0.9, 1.0]
BRANCHES = [0, 1]

LINE = re.compile(r"^(\S+), (.*?) \(moves.*ours (\d+) collapsed, (\d+) torn, (\d+) flipped of (\d+); "
                  r"Blender's (\d+), (\d+), (\d+)(?:; the artist's (\d+), (\d+), (\d+))?")


def per_character(text):
    """{character: [poses over their bound, bad triangles]} from the test's output."""
    out = {}
    for line in text.splitlines():
        m = LINE.search(line)
        if not m:
            continue
        g = [int(x) if x is not None else None for x in m.groups()[2:]]
        ours, triangles, blender = sum(g[0:3]), g[3], sum(g[4:7])
        reference = sum(g[7:10]) if g[7] is not None else blender  # the artist's, else Blender's
        c = out.setdefault(m.group(1), [0, 0])
        c[0] += ours > reference + 0.002 * triangles + 2
        c[1] += ours
    return out


def run(tests, setting, log_dir):
    env = dict(os.environ, RS_WEIGHTS="heat=%g bias=%g branch=%d" % setting)
    text = subprocess.run([tests, "--gtest_filter=PosedDeformation.*"], env=env, capture_output=True, text=True).stdout
    if log_dir:
        with open(os.path.join(log_dir, "posed_%g_%g_%d.log" % setting), "w") as f:
            f.write(text)
    return per_character(text)


def choose(runs, left_out=None):
    def cost(s):
        kept = [v for c, v in runs[s].items() if c != left_out]
        return (sum(v[0] for v in kept), sum(v[1] for v in kept))
    return min(runs, key=cost)


def main():
    tests, log_dir = sys.argv[1], (sys.argv[2] if len(sys.argv) > 2 else None)
    runs = {}
    for setting in itertools.product(HEATS, BIASES, BRANCHES):
        runs[setting] = run(tests, setting, log_dir)
        over = sum(v[0] for v in runs[setting].values())
        bad = sum(v[1] for v in runs[setting].values())
        print("heat %g, bias %g, branches %d: %d poses over their bound, %d bad triangles" % (setting + (over, bad)), flush=True)
    best = choose(runs)
    print("\nchosen on all: heat %g, bias %g, branches %d" % best)
    for c in sorted(runs[best]):
        s = choose(runs, c)
        print("%-45s all-in %d over, %3d bad; held out (heat %g, bias %g, branches %d) %d over, %3d bad"
              % ((c, runs[best][c][0], runs[best][c][1]) + s + (runs[s][c][0], runs[s][c][1])))


if __name__ == "__main__":
    main()
