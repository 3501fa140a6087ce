"""Brisa: the ocean virtual environment for sailing robots and USVs.

    import brisa
    env = brisa.make("Eboat63-v0")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Tasks: brisa.task_ids(). Docs: docs/tasks.md. With Gymnasium installed the
envs are gymnasium.Env / gymnasium.vector.VectorEnv and registered as
"brisa/<id>" (gymnasium.make("brisa/Eboat63-v0")).
"""
from __future__ import annotations

import os as _os

if "BRISA_DATA_DIR" not in _os.environ:  # an installed package carries its data
    _here = _os.path.join(_os.path.dirname(__file__), "data")
    if _os.path.isdir(_here):
        _os.environ["BRISA_DATA_DIR"] = _here

from . import _brisa  # noqa: E402
from .envs import Env, VectorEnv  # noqa: E402
from .policy import Policy, load_policy  # noqa: E402
from .spaces import HAVE_GYMNASIUM, Box  # noqa: E402

__version__ = _brisa.__version__
InputError = _brisa.InputError


def task_ids() -> list[str]:
    """Ids of the shipped tasks (data/tasks/*.yaml)."""
    return list(_brisa.task_ids())


def make(task_id: str, **overrides) -> Env:
    """One env of a task; keyword overrides use the task-file keys, e.g.
    make("Eboat63-v0", max_episode_steps=500, reset={"wind_speed_mps": 4})."""
    return Env(task_id, **overrides)


def make_vec(task_id: str, num_envs: int, num_threads: int | None = None, seed: int | None = None,
             **overrides) -> VectorEnv:
    """N envs stepped in C++ threads (default: one per core). With `seed` the
    envs are reset once here (env i with seed + i); reset() again as usual."""
    v = VectorEnv(task_id, num_envs, num_threads, **overrides)
    if seed is not None:
        v.reset(seed=seed)
    return v


def _register_gymnasium() -> None:  # pragma: no cover - needs Gymnasium
    import gymnasium

    for tid in task_ids():
        name = f"brisa/{tid}"
        if name not in gymnasium.registry:
            gymnasium.register(id=name, entry_point="brisa.envs:Env", kwargs={"task_id": tid},
                               vector_entry_point="brisa.envs:VectorEnv", disable_env_checker=False)


if HAVE_GYMNASIUM:  # pragma: no cover
    _register_gymnasium()

__all__ = ["Env", "VectorEnv", "Box", "make", "make_vec", "task_ids", "load_policy", "Policy", "InputError",
           "HAVE_GYMNASIUM"]
