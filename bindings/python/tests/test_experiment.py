"""Experiments from dicts or JSON text: checking, running, progress and cancelling."""
import csv
import json
import os
import tempfile
import unittest

import pidail

TINY = {
    "name": "tiny",
    "demonstrators": [{"policy": "expert", "episodes": 2, "noise": {"kind": "epsilon", "epsilon": 0.3}}],
    "clusterers": [{"kind": "kmeans", "k": 10}],
    "learner": {"kind": "bc", "epochs": 1},
    "seeds": 1,
    "evaluation": {"episodes": 1, "every": 1, "final_episodes": 2},
}


class ExperimentTest(unittest.TestCase):
    def test_check_accepts_dicts_and_json_text(self):
        pidail.check_experiment({})
        pidail.check_experiment(TINY)
        pidail.check_experiment(json.dumps(TINY))
        with self.assertRaises(pidail.InvalidArgumentError) as caught:
            pidail.check_experiment("{not json", source="bad.json")
        self.assertIn("bad.json", caught.exception.message)
        with self.assertRaises(pidail.InvalidArgumentError) as caught:
            pidail.check_experiment(dict(TINY, learner={"kind": "bc", "epochs": 0}))
        self.assertIn("config.learner.epochs", caught.exception.message)
        with self.assertRaises(TypeError):
            pidail.check_experiment(["not", "a", "config"])

    def test_run_writes_the_results_folder(self):
        records = []
        with tempfile.TemporaryDirectory() as tmp:
            out = pidail.run_experiment(TINY, os.path.join(tmp, "results"), progress=records.append)
            self.assertEqual(sorted(os.listdir(out)), ["config.json", "curves.csv", "results.json", "runs.csv", "summary.md"])
            with open(out / "runs.csv", newline="") as f:
                runs = list(csv.DictReader(f))
            self.assertEqual(len(runs), 2, "the unpruned baseline and one clusterer x pruner")
            filled = json.loads((out / "config.json").read_text())
            self.assertEqual(filled["name"], "tiny")
            pidail.check_experiment(filled)  # the filled-in configuration runs as it is
            self.assertIn("tiny", (out / "summary.md").read_text())
        self.assertTrue(records)
        self.assertTrue(all(r.stage == "experiment" for r in records))
        self.assertEqual(records[-1].done, records[-1].total)

    def test_run_without_progress_from_json_text(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = pidail.run_experiment(json.dumps(TINY), os.path.join(tmp, "plain"), source="tiny.json")
            self.assertTrue((out / "results.json").exists())
            results = json.loads((out / "results.json").read_text())
            self.assertTrue(results)

    def test_cancelling_keeps_the_finished_runs(self):
        with tempfile.TemporaryDirectory() as tmp:
            target = os.path.join(tmp, "cancelled")
            with self.assertRaises(pidail.CancelledError) as caught:
                pidail.run_experiment(TINY, target, progress=lambda p: True)
            self.assertIn(target, caught.exception.message)
            self.assertTrue(os.path.exists(os.path.join(target, "summary.md")))


if __name__ == "__main__":
    unittest.main()
