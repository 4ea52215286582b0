#!/usr/bin/env python3
"""The guard logic of scripts/guards.py (ctest: golden_guards) on small fabricated inputs:
a claim count 4 seeds off fails and 3 passes, a mean 3 % off outside the simultaneous 95 %
interval of the difference of the two means fails, inside it passes (and the interval widens
with the after-run's spread), a guard that is gone fails, and the guards are read from `obs_track table`
outputs as the script writes them."""
import os
import sys
import tempfile
import unittest

# tests/regression/ -> the repository root -> scripts/
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "scripts"))
import guards  # noqa: E402


def claim(value, name="C1"):
    return {"kind": "claim", "table": "table1", "case": "", "name": name, "value": value, "std": "", "n": 100,
            "half_width": ""}


def mean(value, half_width=0.0, name="obs_score_s", std=None):
    return {"kind": "mean", "table": "table1", "case": "scenarios/paper/table1/state_cbf.yaml", "name": name,
            "value": value, "std": half_width * 10 / guards.Z95 if std is None else std, "n": 100,
            "half_width": half_width}


class GuardLogic(unittest.TestCase):
    def verdicts(self, before, after):
        return [r[4] for r in guards.compare(before, after)]

    def test_claim_count_within_three_seeds(self):
        self.assertEqual(self.verdicts([claim(75)], [claim(78)]), [True])
        self.assertEqual(self.verdicts([claim(75)], [claim(72)]), [True])
        self.assertEqual(self.verdicts([claim(75)], [claim(79)]), [False])
        self.assertEqual(self.verdicts([claim(75)], [claim(71)]), [False])

    def test_mean_within_two_percent_or_its_interval(self):
        self.assertEqual(self.verdicts([mean(100.0, 1.0)], [mean(101.9)]), [True])   # 1.9 %
        self.assertEqual(self.verdicts([mean(100.0, 1.0)], [mean(103.0)]), [False])  # 3 %, outside +-1
        self.assertEqual(self.verdicts([mean(100.0, 1.0)], [mean(97.0)]), [False])
        self.assertEqual(self.verdicts([mean(100.0, 4.0)], [mean(103.0)]), [True])   # 3 %, inside +-4
        nan = float("nan")
        self.assertEqual(self.verdicts([mean(nan)], [mean(nan)]), [True])
        self.assertEqual(self.verdicts([mean(nan)], [mean(1.0)]), [False])

    def test_mean_interval_is_of_the_difference_and_simultaneous(self):
        # One mean guard: z = 1.96 (Bonferroni over 1). Before: std 5.102 over 100 seeds.
        one = guards.simultaneous_z([mean(100.0, 1.0)])
        self.assertAlmostEqual(one, guards.Z95, places=9)
        # Both runs with that spread: allowed 1.96 * sqrt(2) * 0.5102 = 1.414; 1.9 % passes by the 2 %.
        self.assertEqual(self.verdicts([mean(100.0, 1.0)], [mean(101.9, std=5.102)]), [True])
        # 4 % off, inside +-1.414 * 3 only with three times the after-run's spread.
        self.assertEqual(self.verdicts([mean(100.0, 1.0)], [mean(104.0, std=5.102)]), [False])
        self.assertEqual(self.verdicts([mean(100.0, 1.0)], [mean(104.0, std=40.0)]), [True])
        # 360 mean guards: z = 3.81, and the same 2.5 % move passes that failed alone.
        many = [mean(100.0, 1.0, name=f"m{i}") for i in range(360)]
        self.assertAlmostEqual(guards.simultaneous_z(many), 3.8099, places=3)
        moved_one = [dict(g) for g in many]
        moved_one[0] = mean(102.5, std=5.102, name="m0")
        self.assertEqual(self.verdicts([mean(100.0, 1.0, name="m0")], [moved_one[0]]), [False])
        self.assertTrue(all(self.verdicts(many, moved_one)))
        self.assertFalse(guards.inside_one_sample_interval(many[0], moved_one[0]))

    def test_a_gone_guard_fails_and_a_new_one_passes(self):
        self.assertEqual(self.verdicts([claim(75), claim(50, "C2")], [claim(75)]), [True, False])
        self.assertEqual(self.verdicts([claim(75)], [claim(75), claim(50, "C2")]), [True])

    def test_moved_lists_only_what_changed(self):
        lines = guards.moved([claim(75), mean(100.0, 1.0), claim(3, "C2")], [claim(76), mean(100.0), claim(3, "C2")])
        self.assertEqual(lines, ["table1 C1: 75/100 -> 76/100"])

    def test_guards_read_from_table_outputs_and_written_back(self):
        with tempfile.TemporaryDirectory() as d:
            cols = ["scenario", "seeds"]
            for m in guards.METRICS + guards.BARRIER_METRICS:
                cols += [m + "_mean", m + "_std", m + "_min", m + "_max"]
            cols.append("runs_failed")
            for t in guards.TABLES:
                with open(os.path.join(d, t + "_mc.csv"), "w") as f:
                    f.write(",".join(cols) + "\n")
                    values = ["2.0", "1.0", "0", "9"] * (len(guards.METRICS) + len(guards.BARRIER_METRICS))
                    f.write(",".join([f"scenarios/{t}/a.yaml", "1-4"] + values + ["1"]) + "\n")
                if t in guards.CLAIM_TABLES:
                    with open(os.path.join(d, t + "_claims.csv"), "w") as f:
                        f.write("seed,C1,C2\n1,1,0\n2,1,1\n3,0,0\n")
            got = guards.guards_from_outputs(d)
            c1 = [g for g in got if g["kind"] == "claim" and g["table"] == "table2" and g["name"] == "C1"]
            self.assertEqual([(g["value"], g["n"]) for g in c1], [(2, 3)])
            m = [g for g in got if g["kind"] == "mean" and g["table"] == "table1" and g["name"] == "obs_score_s"][0]
            self.assertEqual(m["n"], 3)  # 4 seeds, 1 failed
            self.assertAlmostEqual(m["half_width"], guards.Z95 * 1.0 / 3 ** 0.5)
            failed = [g for g in got if g["kind"] == "failed" and g["table"] == "barriers"]
            self.assertEqual([g["value"] for g in failed], [1])
            path = os.path.join(d, "guards.csv")
            guards.write_guards(path, got, ["test", "commit=x date=y seeds=1-4"])
            header, back = guards.read_guards(path)
            self.assertEqual(header, ["test", "commit=x date=y seeds=1-4"])
            self.assertTrue(all(self.verdicts(back, got)))
            self.assertEqual(guards.moved(back, got), [])
            # The command line: exit 1 and the failing row when a claim is 4 seeds off.
            worse = [dict(g, value=g["value"] + 4) if g["kind"] == "claim" else g for g in got]
            path2 = os.path.join(d, "after.csv")
            guards.write_guards(path2, worse, ["test", "commit=z date=w seeds=1-4"])
            self.assertEqual(guards.main(["guards.py", "compare", path, path2]), 1)
            self.assertEqual(guards.main(["guards.py", "compare", path, path]), 0)


if __name__ == "__main__":
    unittest.main()
