#!/usr/bin/env python3
"""tools/sweep-diff.py (docs/worlds.md, "Comparing two controllers") on two small sweeps."""
import os
import subprocess
import sys
import tempfile
import unittest

TOOL = os.path.join(os.path.dirname(__file__), "..", "..", "tools", "sweep-diff.py")
HEADER = ("scenario,seed,exit,success,uav_count,goals_reached,uav_obstacle,uav_uav,time_to_goal_s,"
          "completion_time_s,leader_path_m,optimum_m,path_ratio,messages_sent,wall_time_s\n")


def sweep(folder, rows):
    os.makedirs(folder)
    with open(os.path.join(folder, "sweep.csv"), "w") as f:
        f.write(HEADER)
        for name, success, goals, uavs, time, path in rows:
            f.write(f"{name},1,{0 if success else 1},{success},{uavs},{goals},0,0,{time},,{path},,,10,0.1\n")


def diff(*args):
    return subprocess.run([sys.executable, TOOL, *args], capture_output=True, text=True)


class SweepDiff(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        d = self.dir.name
        self.worlds = os.path.join(d, "worlds.csv")
        with open(self.worlds, "w") as f:
            f.write("name,uavs,kind,optimum_m\nw0000-walls-3,3,walls,10\nw0001-cups-5,5,cups,20\n"
                    "w0002-slabs-5,5,slabs,10\n")
        self.before, self.after = os.path.join(d, "before"), os.path.join(d, "after")
        sweep(self.before, [("w0000-walls-3", 1, 3, 3, 30, 12), ("w0001-cups-5", 0, 4, 5, 80, 40),
                            ("w0002-slabs-5", 1, 5, 5, 40, 15)])
        sweep(self.after, [("w0000-walls-3", 1, 3, 3, 25, 11), ("w0001-cups-5", 1, 5, 5, 70, 30),
                           ("w0002-slabs-5", 0, 3, 5, "", 50)])

    def tearDown(self):
        self.dir.cleanup()

    def test_names_the_flights_that_turned_and_the_path_ratios(self):
        r = diff(self.before, self.after, self.worlds)
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = r.stdout.splitlines()
        self.assertEqual(lines[0], "succeeded: 2 -> 2 of 3 (+0; 1 won, 1 lost)")
        self.assertIn("  won: w0001-cups-5 (4 -> 5 of 5)", lines)
        self.assertIn("  lost: w0002-slabs-5 (5 -> 3 of 5)", lines)
        self.assertIn("by kind: cups 0 -> 1 of 1, slabs 1 -> 0 of 1, walls 1 -> 1 of 1", lines)
        self.assertIn("by swarm size: 3 1 -> 1 of 1, 5 1 -> 1 of 2", lines)
        # before: 1.2, 2.0, 1.5 (median 1.5); after: 1.1, 1.5 (the slab flight's leader never arrived)
        self.assertIn("leader path / optimum, before: median 1.500, p90 2.000 (3 flights)", lines)
        self.assertIn("leader path / optimum, after: median 1.500, p90 1.500 (2 flights)", lines)

    def test_kind_from_the_name_without_worlds_csv(self):
        r = diff(self.before, self.after)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("by kind: cups 0 -> 1 of 1, slabs 1 -> 0 of 1, walls 1 -> 1 of 1", r.stdout.splitlines())

    def test_sweeps_of_other_runs_are_refused(self):
        other = os.path.join(self.dir.name, "other")
        sweep(other, [("w0000-walls-3", 1, 3, 3, 30, 12)])
        r = diff(self.before, other)
        self.assertEqual(r.returncode, 2)
        self.assertIn("did not fly the same runs (2 only before, 0 only after)", r.stderr)

    def test_a_missing_folder_is_named(self):
        r = diff(os.path.join(self.dir.name, "nope"), self.after)
        self.assertEqual(r.returncode, 2)
        self.assertIn("nope/sweep.csv", r.stderr)


if __name__ == "__main__":
    unittest.main()
