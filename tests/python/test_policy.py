"""brisa.load_policy: a policy.pt written by `brisa train` acts in Python
torch exactly as in C++ (`brisa eval`): same episodes, same returns."""
import json
import os
import subprocess

import numpy as np
import pytest

torch = pytest.importorskip("torch")
CLI = os.environ.get("BRISA_CLI", "")


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    if not CLI:
        pytest.skip("BRISA_CLI (the brisa binary) not set")
    out = tmp_path_factory.mktemp("train") / "run"
    subprocess.run([CLI, "train", "--env", "Eboat63-v0", "--config", "ppo_paper", "--steps", "2048", "--seed", "3",
                    "--out", str(out), "--quiet"], check=True, capture_output=True)
    return out / "policy.pt"


def test_load_policy_reads_the_metadata_and_maps_into_the_action_box(trained):
    import brisa

    p = brisa.load_policy(str(trained))
    assert (p.env_id, p.obs_dim, p.act_dim) == ("Eboat63-v0", 5, 3)
    obs = np.random.default_rng(0).uniform(-1, 1, size=(64, 5)).astype(np.float32)
    a = p(obs)
    assert a.shape == (64, 3) and a.dtype == np.float32
    assert np.all(a >= -1) and np.all(a <= 1)
    assert np.array_equal(p(obs[3]), a[3])
    with pytest.raises(ValueError, match="expected"):
        p(np.zeros(4, np.float32))


def test_python_torch_and_cpp_give_the_same_episodes(trained):
    import brisa

    episodes, seed = 4, 4242
    r = subprocess.run([CLI, "eval", "--env", "Eboat63-v0", "--policy", str(trained), "--episodes", str(episodes),
                        "--seed", str(seed), "--json"], check=True, capture_output=True, text=True)
    cpp = json.loads(r.stdout)
    p = brisa.load_policy(str(trained))
    env = brisa.make("Eboat63-v0")
    returns, lengths = [], []
    for j in range(episodes):  # brisa eval resets episode j with seed + j
        obs, _ = env.reset(seed=seed + j)
        total, n = 0.0, 0
        while True:
            obs, reward, terminated, truncated, _ = env.step(p(obs))
            total += reward
            n += 1
            if terminated or truncated:
                break
        returns.append(total)
        lengths.append(n)
    assert cpp["mean_length"] == pytest.approx(np.mean(lengths), abs=1e-12)
    assert cpp["mean_return"] == pytest.approx(np.mean(returns), abs=1e-9)
