import numpy as np
import pytest


def oracle(obs: np.ndarray, propeller: bool = True) -> np.ndarray:
    """Steer at the waypoint, sheet = |AWA| / 2, full propeller (obs layout of Eboat62/63)."""
    obs = np.atleast_2d(obs)
    a = [np.abs(obs[:, 4]) * 2 - 1, np.clip(obs[:, 1], -1, 1)]
    if propeller:
        a.append(np.ones(len(obs)))
    return np.stack(a, axis=1).astype(np.float32)


@pytest.fixture
def env63():
    import brisa

    return brisa.make("Eboat63-v0")
