"""The DQN example (examples/dqn) end to end in a few hundred steps, where PyTorch is installed
(tools/setup.sh --with-torch); skipped otherwise. Trains with learning from step 100, runs the
smoke campaign with the binary, evaluates the model into its database (with the pairing check),
prints the table and measures the training objective (reward.py)."""
import os
import subprocess
import sys

import pytest

torch = pytest.importorskip("torch")

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DQN = os.path.join(ROOT, "examples", "dqn")
CAMPAIGN = os.path.join(ROOT, "tests", "python", "small-campaign.yaml")
ECOSIM = os.environ.get("ECOSIM", os.path.join(ROOT, "build", "release", "ecosim"))


def run(*args):
    r = subprocess.run([sys.executable, *args], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_the_dqn_example_trains_evaluates_and_tabulates(tmp_path):
    model = str(tmp_path / "dqn.pt")
    out = run(os.path.join(DQN, "train.py"), "--steps", "300", "--seed", "2", "--out", model,
              "--log-every", "100", "--hp", "learning_starts=100", "--hp", "batch=16")
    assert "wrote" in out and os.path.exists(model)
    log = open(str(tmp_path / "dqn.log.csv")).read().splitlines()
    assert len(log) == 4 and log[-1].startswith("300,")
    assert log[-1].split(",")[5] != "nan"  # it learned: a loss was computed
    db = str(tmp_path / "smoke.db")
    subprocess.run([ECOSIM, "eval", CAMPAIGN, "--out", db, "--quiet"], check=True)
    out = run(os.path.join(DQN, "evaluate.py"), model, "--campaign", CAMPAIGN, "--out", db,
              "--check-pairing", "2")
    assert "pairing: av_with_e from Python = the campaign's, n_c = 20" in out
    assert "4 episodes stored" in out
    table = run(os.path.join(DQN, "table.py"), db)
    assert table.startswith("4 paired episodes")
    assert "| av_without_e | 0-30 |" in table
    reward = run(os.path.join(DQN, "reward.py"), model, "--episodes", "1", "--out",
                 str(tmp_path / "reward.db"))
    assert "1 episodes, reward per step" in reward
    # Evaluated again, the model's stored episodes are not run twice.
    again = run(os.path.join(DQN, "evaluate.py"), model, "--campaign", CAMPAIGN, "--out", db)
    assert "0 episodes stored" in again


def test_a_truncated_model_file_is_refused_with_its_name(tmp_path):
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"PK\x03\x04 not a model")
    r = subprocess.run([sys.executable, os.path.join(DQN, "evaluate.py"), str(bad), "--campaign",
                        CAMPAIGN, "--out", str(tmp_path / "x.db")], capture_output=True, text=True)
    assert r.returncode == 2
    assert f"{bad}: not a DQN model of examples/dqn" in r.stderr
