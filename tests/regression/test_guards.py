#!/usr/bin/env python3
"""The guard logic of scripts/guards.py (ctest: golden_guards) on small fabricated inputs:
McNemar's exact p-value against values worked by hand, a pair of claim vectors with b = 1,
c = 9 flips (p = 0.0215) fails and one with b = 2, c = 8 (p = 0.109) holds, failed runs 4 off
fail and 3 off hold, a mean 3 % off outside the simultaneous 95 % interval of the paired
difference fails and inside it holds (a shift that the unpaired interval would hide fails; a
re-drawn metric with the same distribution holds), a guard that is gone fails, and the guards
are read from `obs_track table` outputs and written back as the script does."""
import math
import os
import random
import sys
import tempfile
import unittest

# tests/regression/ -> the repository root -> scripts/
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "scripts"))
import guards  # noqa: E402


def claim(vector, name="C1"):
    """A claim guard from its per-seed verdicts ('1', '0', '-'), or from a count: its first
    `value` seeds of 100 pass."""
    if isinstance(vector, int):
        vector = "1" * vector + "0" * (100 - vector)
    return {"kind": "claim", "table": "table1", "case": "", "name": name, "value": vector.count("1"), "std": "",
            "n": len(vector) - vector.count("-"), "half_width": "", "per_seed": vector}


def flipped(vector, b, c):
    """vector with its first b passing seeds failing and its first c failing seeds passing."""
    out = list(vector)
    passing = [i for i, x in enumerate(vector) if x == "1"][:b]
    failing = [i for i, x in enumerate(vector) if x == "0"][:c]
    assert len(passing) == b and len(failing) == c
    for i in passing:
        out[i] = "0"
    for i in failing:
        out[i] = "1"
    return "".join(out)


def failed(value):
    return {"kind": "failed", "table": "table2", "case": "scenarios/paper/table2/state_cbf.yaml", "name": "runs_failed",
            "value": value, "std": "", "n": 100, "half_width": "", "per_seed": " ".join(str(s) for s in range(1, value + 1))}


def mean(runs, name="obs_score_s"):
    """A mean guard from its per-seed values (a list, seeds 1..n)."""
    values = list(runs)
    m = sum(values) / len(values)
    std = math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))
    return {"kind": "mean", "table": "table1", "case": "scenarios/paper/table1/state_cbf.yaml", "name": name,
            "value": m, "std": std, "n": len(values), "half_width": guards.Z95 * std / math.sqrt(len(values)),
            "per_seed": "", "runs": {s + 1: v for s, v in enumerate(values)}}


def spread(n=100, centre=100.0, width=30.0, seed=1):
    """n per-seed values with a wide spread between seeds (a metric the seeds change a lot)."""
    rng = random.Random(seed)
    return [centre + width * rng.uniform(-1, 1) for _ in range(n)]


class GuardLogic(unittest.TestCase):
    def verdicts(self, before, after):
        return [r[4] for r in guards.compare(before, after)]

    def test_mcnemar_exact_p_values(self):
        # Worked by hand: b + c = 10, min 1: 2 (C(10,0) + C(10,1)) / 1024 = 22 / 1024; min 2: 2 (1 + 10 + 45) / 1024.
        self.assertEqual(guards.mcnemar_p(1, 9), 0.021484375)
        self.assertEqual(guards.mcnemar_p(9, 1), 0.021484375)
        self.assertEqual(guards.mcnemar_p(2, 8), 0.109375)
        self.assertEqual(guards.mcnemar_p(0, 0), 1.0)
        self.assertEqual(guards.mcnemar_p(3, 3), 1.0)    # 2 * 42 / 64 > 1: capped
        self.assertEqual(guards.mcnemar_p(0, 5), 0.0625)  # 2 / 32: five one-way flips are not significant
        self.assertEqual(guards.mcnemar_p(0, 6), 0.03125)
        # The verdict is decided exactly, at and around the 5 % line.
        for b in range(0, 30):
            for c in range(0, 30):
                self.assertEqual(guards.mcnemar_passes(b, c), guards.mcnemar_p(b, c) >= 0.05, (b, c))

    def test_claims_by_mcnemar_on_the_per_seed_verdicts(self):
        before = "".join("1" if (s * 7) % 4 else "0" for s in range(100))  # 75 of 100 pass
        self.assertEqual(before.count("1"), 75)
        # b = 1, c = 9: 75 -> 83 of 100, p = 0.0215 < 0.05: fails.
        self.assertEqual(self.verdicts([claim(before)], [claim(flipped(before, 1, 9))]), [False])
        self.assertEqual(self.verdicts([claim(before)], [claim(flipped(before, 9, 1))]), [False])
        # b = 2, c = 8: 75 -> 81, p = 0.109: holds, though the count moved by 6 (the former
        # rule allowed 3).
        self.assertEqual(self.verdicts([claim(before)], [claim(flipped(before, 2, 8))]), [True])
        # The same count with 20 seeds swapped each way: p = 1.
        self.assertEqual(self.verdicts([claim(before)], [claim(flipped(before, 20, 20))]), [True])
        # The verdict pairs seeds: 0 -> 6 one way fails (p = 0.031), however the count looks.
        self.assertEqual(self.verdicts([claim(before)], [claim(flipped(before, 0, 6))]), [False])
        self.assertEqual(self.verdicts([claim(before)], [claim(flipped(before, 0, 5))]), [True])
        # A seed not evaluated in one run (a run failed) is left out of the pairs.
        after = "-" * 9 + flipped(before, 1, 9)[9:]
        b, c = guards.claim_flips(claim(before), claim(after))
        self.assertEqual(guards.mcnemar_passes(b, c), guards.mcnemar_p(b, c) >= 0.05)
        self.assertLess(b + c, 10)
        # No per-seed verdicts (a baseline from before the rule): the guard cannot pass.
        old = dict(claim(before), per_seed="")
        ok, allowed = guards.check_guard(old, claim(before), 3.0)
        self.assertFalse(ok)
        self.assertIn("per-seed", allowed)
        # The table and the moved line say b, c and p.
        rows = guards.compare([claim(before)], [claim(flipped(before, 1, 9))])
        self.assertIn("b=1 c=9 p=0.02148", rows[0][3])
        self.assertEqual(guards.moved([claim(before)], [claim(flipped(before, 2, 8))]),
                         ["table1 C1: 75/100 -> 81/100 (b=2 pass->fail, c=8 fail->pass, McNemar p=0.1094)"])

    def test_failed_runs_within_three(self):
        self.assertEqual(self.verdicts([failed(1)], [failed(4)]), [True])
        self.assertEqual(self.verdicts([failed(4)], [failed(1)]), [True])
        self.assertEqual(self.verdicts([failed(0)], [failed(4)]), [False])
        self.assertEqual(self.verdicts([failed(5)], [failed(1)]), [False])
        self.assertEqual(guards.moved([failed(0)], [failed(2)]),
                         ["table2 state_cbf runs_failed: 0/100 -> 2/100 (lost seeds: none -> 1 2)"])

    def test_mean_within_two_percent_or_the_paired_interval(self):
        base = spread()
        # 1.9 % on every seed: the 2 % holds it.
        self.assertEqual(self.verdicts([mean(base)], [mean([v * 1.019 for v in base])]), [True])
        # 3 % on every seed with a little noise: the paired difference is +3 with a small spread:
        # outside its interval, though the unpaired interval (1.96 sqrt(2) 17 / 10 = 4.8) would hold it.
        rng = random.Random(2)
        shifted = [v * 1.03 + rng.uniform(-1, 1) for v in base]
        self.assertEqual(self.verdicts([mean(base)], [mean(shifted)]), [False])
        b, a = mean(base), mean(shifted)
        self.assertLess(abs(a["value"] - b["value"]), guards.Z95 * math.sqrt(b["std"] ** 2 / 100 + a["std"] ** 2 / 100))
        self.assertEqual(self.verdicts([mean(base)], [mean([v * 0.97 + rng.uniform(-1, 1) for v in base])]), [False])
        # The same 3 % on a metric that is re-drawn seed by seed (chaotic: after independent of
        # before): the paired spread is the seeds' own, and the move is inside the interval.
        redrawn = [v * 1.03 for v in spread(seed=7)]
        self.assertEqual(self.verdicts([mean(base)], [mean(redrawn)]), [True])
        self.assertLess(guards.paired_difference(mean(base), mean(redrawn))[2], 101)
        # The pairs are by seed: the same values in another seed order are a different pairing.
        d, std, n = guards.paired_difference(mean([1.0, 2.0, 3.0]), mean([2.0, 3.0, 4.0]))
        self.assertEqual((d, std, n), (1.0, 0.0, 3))
        nan = float("nan")
        self.assertEqual(self.verdicts([dict(mean(base), value=nan)], [dict(mean(base), value=nan)]), [True])
        self.assertEqual(self.verdicts([dict(mean(base), value=nan)], [mean(base)]), [False])
        # Without per-seed values in the baseline, a mean that moved over 2 % cannot pass.
        self.assertEqual(self.verdicts([dict(mean(base), runs={})], [mean(redrawn)]), [False])

    def test_mean_interval_is_simultaneous(self):
        one = guards.simultaneous_z([mean(spread())])
        self.assertAlmostEqual(one, guards.Z95, places=9)
        many = [mean(spread(), name=f"m{i}") for i in range(360)]
        self.assertAlmostEqual(guards.simultaneous_z(many), 3.8099, places=3)
        # A 2.5 % shift with a paired noise that puts it between the one-guard and the 360-guard
        # interval: fails alone, holds among 360.
        base = spread()
        after = [v + 2.5 + (9.0 if s % 2 else -9.0) for s, v in enumerate(base)]  # d: 2.5 +- 9.045
        d, std, n = guards.paired_difference(mean(base), mean(after))
        self.assertAlmostEqual(d, 2.5)
        self.assertGreater(abs(d), guards.MEAN_RELATIVE * mean(base)["value"])
        self.assertGreater(abs(d), guards.Z95 * std / 10)
        self.assertLess(abs(d), 3.8099 * std / 10)
        self.assertEqual(self.verdicts([mean(base, name="m0")], [mean(after, name="m0")]), [False])
        moved_one = [dict(g) for g in many]
        moved_one[0] = mean(after, name="m0")
        many[0] = mean(base, name="m0")
        self.assertTrue(all(self.verdicts(many, moved_one)))

    def test_a_gone_guard_fails_and_a_new_one_passes(self):
        self.assertEqual(self.verdicts([claim(75), claim(50, "C2")], [claim(75)]), [True, False])
        self.assertEqual(self.verdicts([claim(75)], [claim(75), claim(50, "C2")]), [True])

    def test_moved_lists_only_what_changed(self):
        base = spread()
        lines = guards.moved([claim(75), mean(base), claim(3, "C2")], [claim(76), mean(base), claim(3, "C2")])
        self.assertEqual(lines, ["table1 C1: 75/100 -> 76/100 (b=0 pass->fail, c=1 fail->pass, McNemar p=1)"])

    def test_guards_read_from_table_outputs_and_written_back(self):
        with tempfile.TemporaryDirectory() as d:
            for t in guards.TABLES:
                metrics = guards.metrics_of(t)
                cols = ["scenario", "seeds"]
                for m in metrics:
                    cols += [m + "_mean", m + "_std", m + "_min", m + "_max"]
                cols.append("runs_failed")
                with open(os.path.join(d, t + "_mc.csv"), "w") as f:
                    f.write(",".join(cols) + "\n")
                    values = ["2.0", "1.0", "0", "9"] * len(metrics)
                    f.write(",".join([f"scenarios/{t}/a.yaml", "1-4"] + values + ["1"]) + "\n")
                with open(os.path.join(d, t + "_runs.csv"), "w") as f:
                    # Seed 4 failed; the per-seed values are those `table --runs` writes (12 digits).
                    f.write(",".join(["scenario", "seed"] + metrics) + "\n")
                    for seed, v in ((1, "1.00000000004"), (2, "2"), (3, "3")):
                        f.write(",".join([f"scenarios/{t}/a.yaml", str(seed)] + [v] * len(metrics)) + "\n")
                    f.write(",".join([f"scenarios/{t}/a.yaml", "4"] + [""] * len(metrics)) + "\n")
                if t in guards.CLAIM_TABLES:
                    with open(os.path.join(d, t + "_claims.csv"), "w") as f:
                        f.write("seed,C1,C2\n1,1,0\n2,1,1\n3,0,0\n")
            got = guards.guards_from_outputs(d)
            c1 = [g for g in got if g["kind"] == "claim" and g["table"] == "table2" and g["name"] == "C1"]
            self.assertEqual([(g["value"], g["n"], g["per_seed"]) for g in c1], [(2, 3, "110-")])
            m = [g for g in got if g["kind"] == "mean" and g["table"] == "table1" and g["name"] == "obs_score_s"][0]
            self.assertEqual(m["n"], 3)  # 4 seeds, 1 failed
            self.assertAlmostEqual(m["half_width"], guards.Z95 * 1.0 / 3 ** 0.5)
            self.assertEqual(m["runs"], {1: 1.0, 2: 2.0, 3: 3.0})  # 9 significant digits
            failed_rows = [g for g in got if g["kind"] == "failed" and g["table"] == "barriers"]
            self.assertEqual([(g["value"], g["per_seed"]) for g in failed_rows], [(1, "4")])
            path = os.path.join(d, "guards.csv")
            guards.write_guards(path, got, ["test", "commit=x date=y seeds=1-4"])
            self.assertTrue(os.path.exists(os.path.join(d, "guards_runs.csv")))
            header, back = guards.read_guards(path)
            self.assertEqual(header, ["test", "commit=x date=y seeds=1-4"])
            self.assertTrue(all(self.verdicts(back, got)))
            self.assertEqual(guards.moved(back, got), [])
            self.assertEqual([g["runs"] for g in back if g["kind"] == "mean"], [g["runs"] for g in got if g["kind"] == "mean"])
            # The command line: exit 1 and the failing row when a claim's seeds flip one way:
            # 6 of them would be needed to reach 5 %, 3 seeds give no more than p = 0.25.
            worse = [dict(g, per_seed="111-") if g["kind"] == "claim" else g for g in got]
            path2 = os.path.join(d, "after.csv")
            guards.write_guards(path2, worse, ["test", "commit=z date=w seeds=1-4"])
            self.assertEqual(guards.main(["guards.py", "compare", path, path2]), 0)
            # A mean that moved by 50 % on every seed: the paired interval is 0 wide; exit 1.
            shifted = [dict(g, value=g["value"] * 1.5, runs={s: v * 1.5 for s, v in g["runs"].items()})
                       if g["kind"] == "mean" else g for g in got]
            path3 = os.path.join(d, "after3.csv")
            guards.write_guards(path3, shifted, ["test", "commit=z date=w seeds=1-4"])
            self.assertEqual(guards.main(["guards.py", "compare", path, path3]), 1)
            self.assertEqual(guards.main(["guards.py", "compare", path, path]), 0)
            # A guard file whose claims were re-drawn with b=1, c=9 over 100 seeds fails on the
            # command line as well (the constructed pair of the rule's text).
            before = "".join("1" if (s * 7) % 4 else "0" for s in range(100))
            p100a, p100b = os.path.join(d, "c100a.csv"), os.path.join(d, "c100b.csv")
            guards.write_guards(p100a, [claim(before)], ["test", "commit=a date=b seeds=1-100"])
            guards.write_guards(p100b, [claim(flipped(before, 1, 9))], ["test", "commit=c date=d seeds=1-100"])
            self.assertEqual(guards.main(["guards.py", "compare", p100a, p100b]), 1)
            guards.write_guards(p100b, [claim(flipped(before, 2, 8))], ["test", "commit=c date=d seeds=1-100"])
            self.assertEqual(guards.main(["guards.py", "compare", p100a, p100b]), 0)


if __name__ == "__main__":
    unittest.main()
