#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes FrozenLake+ (../shared/bench/frozenlake/README.md) in btsynth's
language: the lake as a world, its holes as a zone the mission avoids, the
beast as an agent that chases the robot and moves every other step, and one
G F goal per goal cell.

  frozenlake_to_bts.py INSTANCE.txt [--cycles K]     an instance file
  frozenlake_to_bts.py --random N [--seed S]          a lake of any size, with
      EffBT's densities (about 11 % holes, one goal per 26 cells; agent at
      (1,1), beast at (N-1, N))
"""
import argparse
import random
import sys


def read_instance(path):
    inst = {"goals": [], "holes": []}
    for line in open(path):
        words = line.split("#")[0].split()
        if not words:
            continue
        key, *vals = words
        if key == "size":
            inst["size"] = int(vals[0])
        elif key in ("agent", "beast"):
            inst[key] = (int(vals[0]), int(vals[1]))
        elif key == "goal":
            inst["goals"].append((int(vals[0]), int(vals[1])))
        elif key == "hole":
            inst["holes"].append((int(vals[0]), int(vals[1])))
    return inst


def random_instance(n, seed):
    rng = random.Random(seed)
    agent, beast = (1, 1), (n - 1, n)
    cells = [(r, c) for r in range(1, n + 1) for c in range(1, n + 1) if (r, c) not in (agent, beast)]
    rng.shuffle(cells)
    holes = sorted(cells[: round(0.11 * n * n)])
    goals = sorted(cells[len(holes): len(holes) + max(1, round(n * n / 26))])
    return {"size": n, "agent": agent, "beast": beast, "goals": goals, "holes": holes}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("instance", nargs="?")
    ap.add_argument("--random", type=int, metavar="N")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--cycles", type=int, default=3)
    a = ap.parse_args()
    if (a.instance is None) == (a.random is None):
        ap.error("give an instance file or --random N")
    inst = read_instance(a.instance) if a.instance else random_instance(a.random, a.seed)
    n = inst["size"]
    cell = lambda rc: "(%d,%d)" % rc
    out = sys.stdout
    src = (a.instance or "--random %d --seed %d" % (a.random, a.seed)) + " --cycles %d" % a.cycles
    out.write("# FrozenLake+ %dx%d (EffBT's game; bench/agents/frozenlake_to_bts.py %s).\n" % (n, n, src))
    out.write("# The robot crosses a frozen lake: never into a hole, never meeting the beast,\n"
              "# which chases it and moves every other step; every goal visited again and again.\n")
    out.write("world %d by %d moves 8\n" % (n, n))
    out.write("region hole = %s\n" % " ".join(cell(h) for h in inst["holes"]))
    for i, g in enumerate(inst["goals"], 1):
        out.write("region g%d = %s\n" % (i, cell(g)))
    out.write("robot R at %s\n" % cell(inst["agent"]))
    out.write("agent B at %s moves 8 every 2 steps chases R\n" % cell(inst["beast"]))
    out.write("action MoveTo(p) pre - eff at(R, p)\n")
    goals = " & ".join("G F g%d" % i for i in range(1, len(inst["goals"]) + 1))
    out.write("mission m: G !hole & %s\n" % goals)
    out.write("run %d cycles\n" % a.cycles)
    out.write("check m\n")


if __name__ == "__main__":
    main()
