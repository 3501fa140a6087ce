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
    assert np.allclose(p(obs[3]), a[3], atol=1e-6)  # one row vs a batch: BLAS rounding may differ
    with pytest.raises(ValueError, match="expected"):
        p(np.zeros(4, np.float32))


def test_python_torch_and_cpp_give_the_same_episodes(trained):
    import brisa

    episodes, seed = 4, 4242
    r = subprocess.run([CLI, "eval", "--env", "Eboat63-v0", "--policy", str(trained), "--episodes", str(episodes),
                        "--seed", str(seed), "--json"], check=True, capture_output=True, text=True)
    cpp = json.loads(r.stdout)
    # brisa eval runs these 4 episodes side by side (episode j reset with
    # seed + j) and a TorchScript policy on one observation at a time (BLAS
    # rounding depends on the batch shape): the same here.
    p = brisa.load_policy(str(trained))
    envs = [brisa.make("Eboat63-v0") for _ in range(episodes)]
    obs = np.stack([e.reset(seed=seed + j)[0] for j, e in enumerate(envs)])
    running = [True] * episodes
    returns, lengths = [0.0] * episodes, [0] * episodes
    while any(running):
        for j, e in enumerate(envs):
            if not running[j]:
                continue
            obs[j], _, terminated, truncated, info = e.step(p(obs[j:j + 1])[0])
            lengths[j] += 1
            if terminated or truncated:
                running[j] = False
                returns[j] = info["episode_return"]  # the C++ double sum, as brisa eval reports it
    assert cpp["mean_length"] == pytest.approx(np.mean(lengths), abs=1e-12)
    assert cpp["mean_return"] == pytest.approx(np.mean(returns), abs=1e-12)
