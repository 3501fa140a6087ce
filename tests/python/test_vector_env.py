"""brisa.VectorEnv: shapes, seed + i, NEXT_STEP autoreset, thread-count
determinism, bad actions."""
import hashlib
import threading

import numpy as np
import pytest

import brisa


def test_shapes_and_spaces():
    v = brisa.make_vec("Eboat63-v0", 4, num_threads=2)
    assert v.num_envs == 4 and v.num_threads == 2
    assert v.observation_space.shape == (4, 5) and v.action_space.shape == (4, 3)
    assert v.single_observation_space.shape == (5,)
    obs, infos = v.reset(seed=0)
    assert obs.shape == (4, 5) and obs.dtype == np.float32
    assert infos["distance_m"].shape == (4,) and infos["_distance_m"].all()
    obs, rew, term, trunc, infos = v.step(v.action_space.sample())
    assert rew.shape == (4,) and rew.dtype == np.float32
    assert term.dtype == np.bool_ and trunc.dtype == np.bool_
    assert v.metadata["autoreset_mode"] is not None


def test_env_i_is_seeded_with_seed_plus_i():
    v = brisa.make_vec("Eboat63-v0", 3, num_threads=1)
    obs, _ = v.reset(seed=40)
    for i in range(3):
        o, _ = brisa.make("Eboat63-v0").reset(seed=40 + i)
        assert np.array_equal(obs[i], o)


def test_next_step_autoreset():
    v = brisa.make_vec("Eboat63-v0", 2, num_threads=2, max_episode_steps=3)
    v.reset(seed=1)
    single = brisa.make("Eboat63-v0", max_episode_steps=3)
    single.reset(seed=1)
    zero = np.zeros((2, 3), np.float32)
    for k in range(3):
        obs, rew, term, trunc, infos = v.step(zero)
        ref = single.step(zero[0])
        assert np.array_equal(obs[0], ref[0])
    assert trunc.all() and infos["_episode_length"].all() and (infos["episode_length"] == 3).all()
    obs, rew, term, trunc, infos = v.step(np.ones((2, 3), np.float32))  # reset step: action ignored
    ref_obs, _ = single.reset()
    assert np.array_equal(obs[0], ref_obs)
    assert (rew == 0).all() and not term.any() and not trunc.any()
    assert not infos["_episode"].any()


def test_bit_identical_for_one_two_and_eight_threads():
    digests = []
    for threads in (1, 2, 8):
        v = brisa.make_vec("Eboat63-v0", 8, num_threads=threads)
        v.reset(seed=7)
        rng = np.random.default_rng(3)
        h = hashlib.sha256()
        for _ in range(125):  # 125 x 8 = 1,000 env steps
            obs, rew, term, trunc, _ = v.step(rng.uniform(-1, 1, (8, 3)).astype(np.float32))
            for a in (obs, rew, term, trunc):
                h.update(a.tobytes())
        digests.append(h.hexdigest())
    assert digests[0] == digests[1] == digests[2]


def test_env_i_of_a_vector_env_is_the_single_env_with_seed_plus_i():
    # six envs: one batched group of four and one of two; random actions,
    # episodes ending (and autoreset) along the way
    v = brisa.make_vec("Eboat63-v0", 6, num_threads=2)
    v.reset(seed=20)
    singles = [brisa.make("Eboat63-v0") for _ in range(6)]
    for i, s in enumerate(singles):
        s.reset(seed=20 + i)
    rng = np.random.default_rng(4)
    restart = [False] * 6
    ends = 0
    for _ in range(60):
        a = rng.uniform(-1, 1, (6, 3)).astype(np.float32)
        obs, rew, term, trunc, _ = v.step(a)
        for i, s in enumerate(singles):
            if restart[i]:
                o, _ = s.reset()
                r = 0.0
                restart[i] = False
            else:
                o, r, te, tr, _ = s.step(a[i])
                restart[i] = te or tr
                ends += te or tr
            assert np.array_equal(obs[i], o) and rew[i] == np.float32(r)
    assert ends >= 2


def test_bad_actions_raise_value_error():
    v = brisa.make_vec("Eboat63-v0", 2, num_threads=2)
    v.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(3,\), expected \(2, 3\)"):
        v.step(np.zeros(3, np.float32))
    bad = np.zeros((2, 3), np.float32)
    bad[1, 2] = np.nan
    with pytest.raises(ValueError, match=r"actions\[1\]\[2\] = nan: must be finite"):
        v.step(bad)
    with pytest.raises(ValueError, match="dtype"):
        v.step(np.zeros((2, 3), np.int32))


def test_a_resetting_envs_action_is_not_checked():
    # the step that autoresets an env ignores its action (docs/tasks.md), as in C++
    v = brisa.make_vec("Eboat63-v0", 2, num_threads=1, max_episode_steps=1)
    v.reset(seed=0)
    _, _, _, truncated, _ = v.step(np.zeros((2, 3), np.float32))
    assert truncated.all()
    nan = np.zeros((2, 3), np.float64)
    nan[0, 0] = np.nan
    _, rewards, _, _, _ = v.step(nan)  # resets both
    assert (rewards == 0).all()
    with pytest.raises(ValueError, match=r"actions\[0\]\[0\] = nan: must be finite"):  # env 0 steps now
        v.step(nan)
    inf = np.zeros((2, 3), np.float64)
    inf[1, 1] = -np.inf  # float64, which is clipped before the core sees it: still an error
    with pytest.raises(ValueError, match=r"actions\[1\]\[1\] = -inf: must be finite"):
        v.step(inf)


def test_gymnasium_vector_attributes_and_seeded_np_random():
    v = brisa.make_vec("Eboat63-v0", 2, num_threads=1)
    assert v.unwrapped is v and v.render() is None and hasattr(v, "spec")
    v.reset(seed=7)
    x = v.np_random.random()
    v.reset(seed=7)
    assert v.np_random.random() == x


def test_info_masks_are_separate_arrays():
    v = brisa.make_vec("Eboat63-v0", 2, num_threads=1)
    _, infos = v.reset(seed=0)
    infos["_is_success"][0] = False
    assert infos["_distance_m"].all() and infos["_collided"].all()


@pytest.mark.parametrize("num_envs, num_threads", [(2.7, None), (0, None), (True, None), (2, -1), (2, 1.5)])
def test_bad_sizes_raise_value_error(num_envs, num_threads):
    with pytest.raises(ValueError, match="num_envs|num_threads"):
        brisa.make_vec("Eboat63-v0", num_envs, num_threads=num_threads)


def test_one_vector_env_from_two_python_threads():
    # calls wait for each other (one at a time on the env's pool); before, this crashed
    v = brisa.make_vec("Eboat63-v0", 8, num_threads=2, seed=0)
    v.reset(seed=0)
    a = np.zeros((8, 3), np.float32)
    errors = []

    def loop(reset_too):
        try:
            for k in range(300):
                obs, rewards, _, _, infos = v.step(a)
                assert obs.shape == (8, 5) and np.isfinite(obs).all() and np.isfinite(rewards).all()
                if reset_too and k % 50 == 0:
                    v.reset(seed=k)
                    v.weather(3)
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(repr(e))

    threads = [threading.Thread(target=loop, args=(i == 1,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []


def test_episode_statistics_and_gymnasiums_wrapper(monkeypatch):
    # without Gymnasium Brisa fills RecordEpisodeStatistics' `episode` itself;
    # with it, the key is left to the wrapper, which refuses an info holding it
    from brisa import envs
    assert envs._own_episode_key() == (not envs.HAVE_GYMNASIUM)
    for have_gymnasium in (False, True):
        monkeypatch.setattr(envs, "_own_episode_key", lambda: not have_gymnasium)
        v = brisa.make_vec("Eboat63-v0", 2, num_threads=1, max_episode_steps=2)
        v.reset(seed=0)
        a = np.zeros((2, 3), np.float32)
        _, _, _, _, infos = v.step(a)
        assert not infos["_episode_return"].any()
        _, rewards, _, truncated, infos = v.step(a)
        assert truncated.all() and infos["_episode_return"].all()
        assert (infos["episode_length"] == 2).all()
        assert ("episode" in infos) == (not have_gymnasium)
        e = brisa.make("Eboat63-v0", max_episode_steps=1)
        e.reset(seed=0)
        _, reward, _, truncated, info = e.step(np.zeros(3, np.float32))
        assert truncated and info["episode_length"] == 1 and info["episode_return"] == reward
        assert ("episode" in info) == (not have_gymnasium)
        if not have_gymnasium:
            assert info["episode"] == {"r": reward, "l": 1}
            assert (infos["episode"]["l"] == 2).all()


def test_a_finalizer_that_steps_the_env_does_not_deadlock():
    # Python objects are made with the env's lock free: a finalizer run by a
    # collection inside step() may call the same env (it hung before)
    import faulthandler
    import gc

    v = brisa.make_vec("Eboat63-v0", 2, num_threads=1)
    v.reset(seed=0)
    a = np.zeros((2, 3), np.float32)
    core = v._core  # the binding itself: the collection then lands while it builds the infos
    stepped = []

    class Steps:
        def __del__(self):
            core.step(a)
            stepped.append(True)

    faulthandler.dump_traceback_later(60, exit=True)  # a hang ends the run, loudly
    old = gc.get_threshold()
    try:
        gc.collect()
        gc.set_threshold(1, 1000, 1000)
        cycle = Steps()
        cycle.self = cycle
        del cycle
        for _ in range(5):
            core.step(a)
    finally:
        gc.set_threshold(*old)
        faulthandler.cancel_dump_traceback_later()
    gc.collect()
    assert stepped == [True]
