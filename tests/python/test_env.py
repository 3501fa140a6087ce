"""brisa.Env against the Gymnasium API contract (reset/step signatures and
types, spaces, seeding, render_mode, metadata, np_random) and the task's
reward, terminations and truncation (docs/tasks.md)."""
import numpy as np
import pytest

import brisa
from conftest import oracle


def test_tasks_are_listed():
    assert {"Eboat62-v0", "Eboat63-v0", "Eboat53-v0"} <= set(brisa.task_ids())


def test_reset_and_step_types(env63):
    assert env63.render_mode is None
    assert env63.metadata["render_modes"] == []
    assert env63.observation_space.shape == (5,) and env63.observation_space.dtype == np.float32
    assert env63.action_space.shape == (3,) and env63.action_space.dtype == np.float32
    assert np.all(env63.action_space.low == -1) and np.all(env63.action_space.high == 1)
    out = env63.reset(seed=0)
    assert isinstance(out, tuple) and len(out) == 2
    obs, info = out
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float32 and obs.shape == (5,)
    assert isinstance(info, dict) and info["distance_m"] == 100.0
    assert env63.observation_space.contains(obs)
    out = env63.step(env63.action_space.sample())
    assert len(out) == 5
    obs, reward, terminated, truncated, info = out
    assert obs.dtype == np.float32 and obs.shape == (5,)
    assert type(reward) is float and type(terminated) is bool and type(truncated) is bool
    for key in ("is_success", "distance_m", "collided", "physics_diverged"):
        assert key in info


def test_two_action_task():
    env = brisa.make("Eboat62-v0")
    assert env.action_space.shape == (2,)
    env.reset(seed=1)
    env.step(np.zeros(2, np.float32))


def test_seeding_same_seed_same_episode_other_seed_differs(env63):
    def episode(env, seed):
        obs, _ = env.reset(seed=seed)
        rng = np.random.default_rng(5)
        rows = [obs]
        for _ in range(30):
            obs, *_rest = env.step(rng.uniform(-1, 1, 3).astype(np.float32))
            rows.append(obs)
            if _rest[1] or _rest[2]:
                break
        return np.array(rows)

    a, b = episode(env63, 11), episode(brisa.make("Eboat63-v0"), 11)
    assert np.array_equal(a, b)
    assert not np.array_equal(a[0], episode(env63, 12)[0])


def test_reset_without_seed_continues_and_np_random_is_seeded(env63):
    o1, i1 = env63.reset(seed=3)
    r1 = env63.np_random.random()
    o2, i2 = env63.reset()
    assert i1["wind_speed_mps"] != i2["wind_speed_mps"]
    o3, _ = env63.reset(seed=3)
    assert np.array_equal(o1, o3)
    assert env63.np_random.random() == r1


def test_observations_within_bounds_over_ten_thousand_random_steps():
    env = brisa.make_vec("Eboat63-v0", 16, num_threads=2)
    obs, _ = env.reset(seed=0)
    space = env.single_observation_space
    rng = np.random.default_rng(0)
    for _ in range(625):  # 16 x 625 = 10,000 env steps
        obs, *_ = env.step(rng.uniform(-1, 1, (16, 3)).astype(np.float32))
        assert obs.dtype == np.float32
        assert np.all(obs >= space.low) and np.all(obs <= space.high) and np.all(np.isfinite(obs))


def test_reward_is_algorithm_two_without_propeller():
    env = brisa.make("Eboat62-v0")
    _, info = env.reset(seed=4)
    d_prev, d_max = info["distance_m"], 125.0
    rng = np.random.default_rng(1)
    for _ in range(40):
        _, reward, terminated, truncated, info = env.step(rng.uniform(-1, 1, 2).astype(np.float32))
        d = info["distance_m"]
        expected = 1.0 if d < 5 else -1.0 if d > d_max else (d_prev - d) / d_max
        assert reward == pytest.approx(expected, abs=1e-12)
        d_prev = d
        if terminated or truncated:
            break


def test_oracle_succeeds_in_most_episodes(env63):
    successes, returns = 0, []
    for seed in range(20):
        obs, _ = env63.reset(seed=seed)
        while True:
            obs, reward, terminated, truncated, info = env63.step(oracle(obs)[0])
            if terminated or truncated:
                break
        successes += info["is_success"]
        returns.append(info["episode_return"])
        if info["is_success"]:
            assert terminated and reward == 1.0
    assert successes >= 18
    assert np.mean(returns) > 0.9


def test_motoring_away_terminates_with_minus_one(env63):
    env63.reset(seed=0, options={"wind_speed_mps": 0.0, "heading_rad": np.pi})
    for _ in range(20):
        _, reward, terminated, truncated, info = env63.step(np.array([-1, 0, 1], np.float32))
        if terminated:
            break
    assert terminated and not truncated and reward == -1.0
    assert not info["is_success"] and info["distance_m"] > 125.0


def test_truncated_at_300_steps(env63):
    env63.reset(seed=0, options={"wind_speed_mps": 0.0})
    for k in range(1, 301):
        _, _, terminated, truncated, info = env63.step(np.array([-1, 0, 0], np.float32))
        assert not terminated
        assert truncated == (k == 300)
    assert info["episode_length"] == 300


def test_step_after_the_end_needs_a_reset():
    env = brisa.make("Eboat63-v0", max_episode_steps=1)
    env.reset(seed=0)
    assert env.step(np.zeros(3, np.float32))[3]
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(3, np.float32))
    assert env.spec is None or env.spec.id.startswith("brisa/")


def test_overrides_and_bad_overrides():
    env = brisa.make("Eboat63-v0", max_episode_steps=3, reset={"wind_speed_mps": 4})
    _, info = env.reset(seed=0)
    assert info["wind_speed_mps"] == 4
    with pytest.raises(ValueError, match="max_episode_step"):
        brisa.make("Eboat63-v0", max_episode_step=3)
    with pytest.raises(ValueError, match="unknown task id"):
        brisa.make("Eboat00-v0")
    with pytest.raises(ValueError, match="render"):
        brisa.make("Eboat63-v0", render_mode="human")


@pytest.mark.parametrize(
    "action, message",
    [
        (np.zeros(2, np.float32), r"shape \(2,\), expected \(3,\)"),
        (np.zeros((1, 3), np.float32), r"shape \(1, 3\), expected \(3,\)"),
        (np.array([0, np.nan, 0], np.float32), "non-finite"),
        (np.array([0, 0, np.inf], np.float32), "non-finite"),
        (np.array([0, 0, 1]), "dtype int64"),
        (np.array(["a", "b", "c"]), "dtype"),
    ],
)
def test_bad_actions_raise_value_error(env63, action, message):
    env63.reset(seed=0)
    with pytest.raises(ValueError, match=message):
        env63.step(action)
    assert env63._core.steps == 0


def test_bad_reset_options():
    env = brisa.make("Eboat63-v0")
    with pytest.raises(ValueError, match="unknown key 'wind'"):
        env.reset(seed=0, options={"wind": 3})


def test_obstacle_task_collides_straight_on():
    env = brisa.make("Eboat93-v0")
    assert env.observation_space.shape == (10,)
    obs, _ = env.reset(seed=0, options={"heading_rad": 0.0, "wind_speed_mps": 0.0,
                                        "obstacle_ahead_m": 40.0, "obstacle_lateral_m": 0.0})
    assert obs[7] < 0.5  # the box ahead, ~38 m of the scanner's 60 m
    for _ in range(60):
        obs, reward, terminated, truncated, info = env.step(np.array([-1, 0, 1], np.float32))
        if terminated or truncated:
            break
    assert terminated and info["collided"] and reward == -1.0 and not info["is_success"]


def test_reset_options_obstacles_and_full_scans():
    env = brisa.Env("Eboat93-v0")
    obstacles = [{"type": "buoy", "north_m": 20.0, "east_m": 0.0, "radius_m": 2.0, "name": "mark"},
                 {"type": "box", "north_m": 40.0, "east_m": 10.0, "length_m": 3.0, "width_m": 1.0, "heading_deg": 30.0},
                 {"type": "island", "polygon": [[60, -20], [70, -20], [65, -10]]}]
    env.reset(seed=0, options={"heading_rad": 0.0, "obstacles": obstacles})
    scan = env.scan()
    assert scan["ranges_m"].shape == (121,) and scan["sectors_m"].shape == (5,)
    ahead = scan["ranges_m"][60]  # the middle ray looks along the bow, at the buoy 20 m ahead
    assert 15.0 < ahead < 20.0 and scan["obstacle"][60] == 0
    assert scan["sectors_m"].min() == pytest.approx(scan["ranges_m"].min(), abs=1e-9)
    with pytest.raises(ValueError, match="radius_m"):
        env.reset(seed=0, options={"obstacles": [{"type": "buoy", "north_m": 1, "east_m": 0}]})
    with pytest.raises(ValueError, match="unknown key"):
        env.reset(seed=0, options={"obstacles": [{"type": "buoy", "north_m": 1, "east_m": 0, "radius_m": 1, "r": 2}]})
    with pytest.raises(ValueError, match="not one of"):
        env.reset(seed=0, options={"obstacles": [{"type": "rock"}]})
    assert brisa.Env("Eboat63-v0").scan() is None


def test_box_contains_a_list_as_gymnasium_does(env63):
    # a list is taken in the box's dtype (Gymnasium's Box.contains), not as float64
    assert [0.0, 0.0, 0.0] in env63.action_space
    assert env63.action_space.contains([0.5, -1.0, 1.0])
    assert [0.0, 2.0, 0.0] not in env63.action_space
    assert [0.0, 0.0] not in env63.action_space
    assert ["a", "b", "c"] not in env63.action_space


def test_a_huge_float64_action_is_clipped_as_documented():
    a, b = brisa.make("Eboat63-v0"), brisa.make("Eboat63-v0")
    a.reset(seed=3)
    b.reset(seed=3)
    out_a = a.step(np.array([1e39, -1e300, 0.5]))  # overflowed float32 to inf before
    out_b = b.step(np.array([1.0, -1.0, 0.5], np.float32))
    assert np.array_equal(out_a[0], out_b[0]) and out_a[1] == out_b[1]


def test_a_bad_seed_raises_before_anything_is_seeded():
    env = brisa.make("Eboat63-v0")
    env.reset(seed=5)
    state = env.np_random.bit_generator.state
    for seed in (-1, True, 2.5, 2**64):  # 2**64 seeded np_random, then the core refused it
        with pytest.raises(ValueError, match="seed"):
            env.reset(seed=seed)
    assert env.np_random.bit_generator.state == state
    assert env.np_random_seed == 5
    obs, _ = env.reset(seed=7.0)  # a whole float is that integer, for np_random too
    assert env.np_random_seed == 7 and isinstance(env.np_random_seed, int)
    assert (obs == env.reset(seed=7)[0]).all()
    env.reset(seed=2**64 - 1)


def test_env_is_a_context_manager():
    with brisa.make("Eboat63-v0") as env:
        env.reset(seed=0)
    with brisa.make_vec("Eboat63-v0", 2, num_threads=1) as v:
        v.reset(seed=0)
    assert v.closed


def test_reset_option_obstacles_may_move():
    # a vessel crossing ahead at 2 m/s and a buoy towed along a path, as in a scenario file
    env = brisa.Env("Eboat93-v0")
    crossing = {"type": "box", "north_m": 15.0, "east_m": -30.0, "length_m": 6.0, "width_m": 2.0,
                "heading_deg": 90.0, "motion": {"velocity_ne_mps": [0.0, 2.0]}}
    env.reset(seed=0, options={"heading_rad": 0.0, "obstacles": [crossing]})
    assert env.scan()["obstacle"][60] == -1  # not yet in front of the bow
    seen = False
    for _ in range(10):  # 2 s per env step: it is across the bow at about t = 15 s
        env.step(np.zeros(env.action_space.shape, np.float32))
        seen = seen or env.scan()["obstacle"][60] == 0
    assert seen, "the crossing vessel never passed in front of the bow"
    # a buoy towed across the bow 20 m ahead, from 30 m to port: seen ahead only once it has come
    towed = {"type": "buoy", "north_m": 0.0, "east_m": 0.0, "radius_m": 1.0,
             "motion": {"path_ne_m": [[20, -30], [20, 30]], "speed_mps": 2.0, "loop": True}}
    env.reset(seed=0, options={"heading_rad": 0.0, "obstacles": [towed]})
    assert env.scan()["obstacle"][60] == -1
    assert any(env.step(np.zeros(env.action_space.shape, np.float32)) and env.scan()["obstacle"][60] == 0
               for _ in range(10)), "the towed buoy never passed in front of the bow"
    for motion, message in (({"velocity_ne_mps": [1.0]}, "velocity_ne_mps"),
                            ({"path_ne_m": [[0, 0], [1, 0]]}, "speed_mps"),
                            ({"path_ne_m": [[0, 0], [1, 0]], "speed_mps": 0.0}, "speed"),
                            ({"velocity_ne_mps": [1, 0], "path_ne_m": [[0, 0], [1, 0]]}, "give velocity_ne_mps"),
                            ({"velocity_ne_mps": [1, 0], "spin": 1}, "unknown key 'spin'"),
                            ({"path_ne_m": [[0, 0], [1, 0]], "speed_mps": 1.0, "loop": 2}, "True or False"),
                            ({"path_ne_m": [[0, 0], [1, 0], [0, 0]], "speed_mps": 1.0, "loop": True},
                             "repeats its first")):
        with pytest.raises(ValueError, match=message):
            env.reset(seed=0, options={"obstacles": [dict(towed, motion=motion)]})
    island = {"type": "island", "polygon": [[60, -20], [70, -20], [65, -10]], "motion": {"velocity_ne_mps": [1, 0]}}
    with pytest.raises(ValueError, match="does not move"):
        env.reset(seed=0, options={"obstacles": [island]})


@pytest.mark.parametrize("options, message", [
    ({1: 2}, r"reset options: a key must be a string, not 1"),
    ({"obstacles": [{"type": 5, "north_m": 0, "east_m": 0, "radius_m": 1}]}, r"obstacles\[0\]: 'type' must be a string"),
    ({"obstacles": [{"type": "buoy", "north_m": 9, "east_m": 0, "radius_m": 1, "name": 5}]}, r"'name' must be a string"),
    ({"obstacles": [{"type": "buoy", "north_m": 9, "east_m": 0, "radius_m": 1, 3: 4}]}, r"obstacles\[0\]: a key must be"),
    ({"obstacles": [{"type": "buoy", "north_m": 9, "east_m": 0, "radius_m": 1,
                     "motion": {"velocity_ne_mps": [-1e30, 0]}}]}, r"must be at most 100 m/s"),
])
def test_mistyped_reset_options_are_value_errors(options, message):
    # they were a bare RuntimeError "Unable to cast Python instance to C++ type"
    env = brisa.Env("Eboat93-v0")
    with pytest.raises(ValueError, match=message):
        env.reset(seed=0, options=options)



def test_a_refused_reset_ends_the_episode_whatever_the_reason():
    # an unknown key, a mistyped value and a bad value: one rule (the episode ends)
    for bad in ({"x": 1}, {"wind_speed_mps": "fast"}, {"wind_speed_mps": -1.0}):
        e = brisa.make("Eboat63-v0")
        e.reset(seed=0)
        state = e.np_random.bit_generator.state
        with pytest.raises(ValueError):
            e.reset(seed=99, options=bad)
        assert e.np_random.bit_generator.state == state and e.np_random_seed == 0  # nothing reseeded
        with pytest.raises(RuntimeError):
            e.step(np.zeros(3, np.float32))
        v = brisa.make_vec("Eboat63-v0", 2, num_threads=1)
        v.reset(seed=0)
        with pytest.raises(ValueError):
            v.reset(seed=99, options=bad)
        assert v.np_random_seed == 0
        with pytest.raises(RuntimeError):
            v.step(np.zeros((2, 3), np.float32))
        v.reset(seed=1)
        v.step(np.zeros((2, 3), np.float32))
