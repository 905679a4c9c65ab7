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


def test_dqn_trains_on_the_lattice(tmp_path):
    import dqn_lattice
    info, moves, total = dqn_lattice.main(["--total-timesteps", "1500", "--learning-starts",
                                           "200"])
    assert info["reason"] in ("goal", "collision", "time_limit") and moves >= 1
