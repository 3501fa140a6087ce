"""The Gymnasium API over the compiled core: `Env` (one task instance) and
`VectorEnv` (N instances stepped in C++ threads, autoreset NEXT_STEP).
They subclass gymnasium.Env / gymnasium.vector.VectorEnv when Gymnasium is
importable and follow the same contract without it (docs/tasks.md)."""
from __future__ import annotations

import json

import numpy as np

from . import _brisa
from .spaces import HAVE_GYMNASIUM, Box

if HAVE_GYMNASIUM:  # pragma: no cover - depends on the machine
    import gymnasium as _gym

    _EnvBase = _gym.Env
    _VectorBase = _gym.vector.VectorEnv
else:

    class _GymnasiumFallback:
        """What gymnasium.Env and gymnasium.vector.VectorEnv give their
        subclasses: np_random (seeded by reset(seed)), unwrapped, spec, render, close."""

        spec = None  # set by gymnasium.make / make_vec when registered
        _np_random = None
        _np_random_seed = None

        @property
        def np_random(self) -> np.random.Generator:
            if self._np_random is None:
                self._np_random = np.random.default_rng()
                self._np_random_seed = -1  # Gymnasium's mark of an unseeded generator
            return self._np_random

        @np_random.setter
        def np_random(self, value: np.random.Generator):
            self._np_random = value
            self._np_random_seed = -1

        @property
        def np_random_seed(self) -> int:
            if self._np_random_seed is None:
                _ = self.np_random
            return self._np_random_seed

        def __enter__(self):
            return self

        def __exit__(self, *args):
            self.close()
            return False

        @property
        def unwrapped(self):
            return self

        def render(self):
            return None

        def close(self, **kwargs):
            pass

    _EnvBase = _GymnasiumFallback
    _VectorBase = _GymnasiumFallback


def _own_episode_key() -> bool:
    """Whether Brisa itself puts RecordEpisodeStatistics' `episode` into
    infos: only without Gymnasium. With it, that key is the wrapper's
    (gymnasium.wrappers.RecordEpisodeStatistics and its vector form refuse
    an info that already holds it); `episode_return` / `episode_length`
    are there either way."""
    return not HAVE_GYMNASIUM


def _overrides_text(overrides: dict) -> str:
    return json.dumps(overrides) if overrides else ""


def _check_action(action, shape, finite: bool = True) -> np.ndarray:
    """finite=False leaves the finiteness check to the core (a vector env
    ignores, and so does not check, the action of an env it resets)."""
    a = np.asarray(action)
    if a.dtype.kind != "f":
        raise ValueError(f"action has dtype {a.dtype}, expected a floating dtype (float32) of shape {shape}")
    if a.shape != shape:
        raise ValueError(f"action has shape {a.shape}, expected {shape} (float32 in [-1, 1])")
    if finite and not np.all(np.isfinite(a)):
        raise ValueError(f"action {a.tolist()} has a non-finite value; expected finite values in [-1, 1]")
    if a.dtype != np.float32:  # clipped as the core clips, before float32 could overflow (an inf stays one)
        a = np.where(np.isinf(a), a, np.clip(a, -1.0, 1.0))
    return a.astype(np.float32, copy=False)


def _seed_value(seed):
    if seed is None:
        return None
    if isinstance(seed, bool) or int(seed) != seed:
        raise ValueError(f"seed {seed!r}: expected a non-negative integer")
    seed = int(seed)
    if seed < 0 or seed > 2**64 - 1:
        raise ValueError(f"seed {seed}: expected an integer in 0 .. 2**64 - 1")
    return seed


class Env(_EnvBase):
    """One waypoint-task env: `reset(seed=None, options=None) -> (obs, info)`,
    `step(action) -> (obs, reward, terminated, truncated, info)`."""

    metadata = {"render_modes": [], "render_fps": 0.5}

    def __init__(self, task_id: str = "Eboat63-v0", render_mode=None, **overrides):
        if render_mode is not None:
            raise ValueError(f"render_mode {render_mode!r}: Brisa envs render nothing (render_modes: [])")
        self.render_mode = None
        self._core = _brisa.Env(task_id, _overrides_text(overrides))
        self.task = self._core.task
        self.metadata = dict(self.metadata, render_fps=1.0 / self.task["control_period_s"])
        self.observation_space = Box(np.array(self._core.obs_low, np.float32),
                                     np.array(self._core.obs_high, np.float32), dtype=np.float32)
        self.action_space = Box(np.array(self._core.act_low, np.float32),
                                np.array(self._core.act_high, np.float32), dtype=np.float32)
        self._np_random = None
        self._np_random_seed = None

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        core_seed = _seed_value(seed)  # checked before anything is seeded
        out = self._core.reset(core_seed, dict(options or {}))  # a refused reset seeds nothing
        if HAVE_GYMNASIUM:  # pragma: no cover
            super().reset(seed=core_seed)
        elif core_seed is not None:
            self._np_random = np.random.default_rng(core_seed)
            self._np_random_seed = core_seed
        return out

    def step(self, action):
        a = _check_action(action, self.action_space.shape)
        obs, reward, terminated, truncated, info = self._core.step(a)
        episode = info.get("episode")
        if episode is not None:
            info["episode_return"], info["episode_length"] = episode["r"], episode["l"]
            if not _own_episode_key():
                del info["episode"]
        return obs, float(reward), bool(terminated), bool(truncated), info

    def set_weather(self, **change):
        """Changes the weather now ("atmospheric control"): wind_speed_mps,
        wind_from_deg (the mean wind), current_speed_mps, current_to_deg,
        gust_intensity, gust_time_constant_s, gust_cell_m, shift_std_deg,
        shift_time_constant_s. Unset keys keep their value; the task's draws
        apply again at the next reset. Deterministic."""
        self._core.set_weather(change)

    def weather(self) -> dict:
        """The weather now: mean and actual wind, wind-coupled sea, current."""
        return self._core.weather()

    def scan(self):
        """The latest full ray scan (taken with each observation) as a dict:
        t_s, ranges_m (121 rays, starboard outer first), obstacle (index per
        ray, -1 none), sectors_m; None when the task has no scanner."""
        return self._core.scan()

    def __repr__(self) -> str:
        return f"<brisa.Env {self.task['id']}>"


class VectorEnv(_VectorBase):
    """N envs of one task in C++ threads (`num_threads`), autoreset NEXT_STEP:
    the step after an episode ends returns that env's first observation
    with reward 0 and terminated = truncated = False. reset(seed) seeds env i
    with seed + i. Batched calls release the GIL."""

    metadata = {"render_modes": [], "autoreset_mode": "NextStep"}

    def __init__(self, task_id: str = "Eboat63-v0", num_envs: int = 1, num_threads: int | None = None,
                 **overrides):
        if isinstance(num_envs, bool) or int(num_envs) != num_envs or num_envs < 1:
            raise ValueError(f"num_envs {num_envs!r}: expected an integer >= 1")
        if num_threads is not None and (isinstance(num_threads, bool) or int(num_threads) != num_threads
                                        or num_threads < 1):
            raise ValueError(f"num_threads {num_threads!r}: expected an integer >= 1, or None (the default)")
        self._core = _brisa.VectorEnv(task_id, _overrides_text(overrides), int(num_envs),
                                      0 if num_threads is None else int(num_threads))
        self.task = self._core.task
        self.num_envs = self._core.num_envs
        self.num_threads = self._core.num_threads
        single = _brisa.Env(task_id, _overrides_text(overrides))
        self.single_observation_space = Box(np.array(single.obs_low, np.float32),
                                            np.array(single.obs_high, np.float32), dtype=np.float32)
        self.single_action_space = Box(np.array(single.act_low, np.float32),
                                       np.array(single.act_high, np.float32), dtype=np.float32)
        n = self.num_envs
        self.observation_space = Box(np.tile(self.single_observation_space.low, (n, 1)),
                                     np.tile(self.single_observation_space.high, (n, 1)), dtype=np.float32)
        self.action_space = Box(np.tile(self.single_action_space.low, (n, 1)),
                                np.tile(self.single_action_space.high, (n, 1)), dtype=np.float32)
        if HAVE_GYMNASIUM:  # pragma: no cover
            try:
                self.metadata = dict(self.metadata, autoreset_mode=_gym.vector.AutoresetMode.NEXT_STEP)
            except AttributeError:
                pass
        self.render_mode = None
        self.closed = False
        self._np_random = None
        self._np_random_seed = None

    @staticmethod
    def _infos(raw: dict) -> dict:
        """Gymnasium vector infos: a value array per key and its `_key` mask;
        `episode_return`, `episode_length` masked where an episode ended, and
        (without Gymnasium, see _own_episode_key) `episode` {r, l} as
        RecordEpisodeStatistics lays it out."""
        end = raw.pop("episode_end")
        ret = np.where(end, raw.pop("episode_return"), 0.0)
        length = np.where(end, raw.pop("episode_length"), 0)
        infos = {}
        for key, value in raw.items():
            infos[key] = value
            infos["_" + key] = np.ones_like(end)  # one array per key: a caller may write into it
        infos["episode_return"], infos["_episode_return"] = ret, end.copy()
        infos["episode_length"], infos["_episode_length"] = length, end.copy()
        if _own_episode_key():
            infos["episode"] = {"r": ret.copy(), "l": length.copy(), "_r": end.copy(), "_l": end.copy()}
            infos["_episode"] = end
        return infos

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        if isinstance(seed, (list, tuple)):
            raise ValueError("seed: give one integer (env i gets seed + i) or None")
        core_seed = _seed_value(seed)
        obs, raw = self._core.reset(core_seed, dict(options or {}))  # a refused reset seeds nothing
        if core_seed is not None:  # np_random as gymnasium.vector.VectorEnv.reset(seed) seeds it
            self._np_random = np.random.default_rng(core_seed)
            self._np_random_seed = core_seed
        return obs, self._infos(raw)

    def step(self, actions):
        a = _check_action(actions, self.action_space.shape, finite=False)
        obs, rewards, terminated, truncated, raw = self._core.step(a)
        return obs, rewards, terminated, truncated, self._infos(raw)

    def set_weather(self, index: int | None = None, **change):
        """Changes the weather of env `index` (all envs when None) now; the
        keys of Env.set_weather."""
        self._core.set_weather(index, change)

    def weather(self, index: int = 0) -> dict:
        """The weather of env `index` now (as Env.weather)."""
        return self._core.weather(index)

    def close(self, **kwargs):
        self.closed = True

    def __repr__(self) -> str:
        return f"<brisa.VectorEnv {self.task['id']} x{self.num_envs}, {self.num_threads} threads>"
