"""A short run of each example (bench/python/examples): they run end to end and write what
they say."""
import json
import os
import sys

import pytest

from conftest import cli

EXAMPLES = os.path.join(os.environ.get("PLANBENCH_SOURCE_DIR", ""), "bench/python/examples")
sys.path.insert(0, EXAMPLES)


def test_td3_trains_and_records_a_run_that_verify_accepts(tmp_path):
    import td3_drive
    out = tmp_path / "td3"
    records = td3_drive.main(["--out", str(out), "--seeds", "1", "--total-timesteps", "1500",
                              "--learning-starts", "500", "--label", "td3-short"])
    (r,) = records
    assert r["label"] == "td3-short" and r["status"] in ("exact", "timeout")
    assert r["extra"]["episodes"] >= 1 and r["learning_curve"]
    v = cli("verify", str(out))
    assert v.returncode == 0, v.stdout + v.stderr
    lines = (out / "records.jsonl").read_text().splitlines()
    assert json.loads(lines[0])["label"] == "td3-short"


def test_dqn_trains_on_the_lattice_and_records_a_run_that_verify_accepts(tmp_path):
    import dqn_lattice
    out = tmp_path / "dqn"
    records = dqn_lattice.main(["--out", str(out), "--seeds", "2", "--total-timesteps", "600",
                                "--learning-starts", "100", "--gradient-steps", "1",
                                "--label", "dqn-short"])
    (r,) = records
    assert r["label"] == "dqn-short" and r["method"] == "python" and r["seed"] == 2
    # 600 steps are far too few to converge: the lattice learners' timeout, with what it learnt.
    assert r["status"] == "timeout" and not r["solved"]
    assert r["extra"]["total_steps"] == sum(e[3] for e in r["learning_curve"]) <= 600
    assert r["extra"]["episodes"] == len(r["learning_curve"]) >= 1
    assert r["extra"]["max_episode_steps"] == 200  # the network preset's episode cap
    p = r["params"]
    assert (p["env"], p["preset"], p["condition"], p["actions"], p["discount"]) == (
        "lattice", "network", "M2", "8", "0.95")
    v = cli("verify", str(out))
    assert v.returncode == 0, v.stdout + v.stderr
    assert [json.loads(l) for l in (out / "records.jsonl").read_text().splitlines()] == records
