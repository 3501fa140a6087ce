"""TorchScript policies written by `brisa train` (policy.pt), on numpy.

    policy = brisa.load_policy("data/policies/eboat63_ppo.pt")
    action = policy(obs)          # obs [obs_dim] or [B, obs_dim], raw env observations

Needs PyTorch (Debian: python3-torch). The file maps raw observations to
actions in the env's action space, normalisation included, exactly as
`brisa eval` runs it in C++ (docs/training.md).
"""
from __future__ import annotations

import numpy as np


class Policy:
    """A loaded policy.pt: call it on observations, get float32 actions."""

    def __init__(self, path: str):
        try:
            import torch
        except ImportError as e:  # pragma: no cover - depends on the machine
            raise ImportError("brisa.load_policy needs PyTorch (Debian: apt-get install python3-torch)") from e
        self._torch = torch
        self.path = path
        self.module = torch.jit.load(path, map_location="cpu")
        self.module.eval()
        self.obs_dim = self._meta("obs_dim", int)
        self.act_dim = self._meta("act_dim", int)
        self.env_id = self._meta("env_id", str)

    def _meta(self, name, kind):
        """A metadata method of brisa's policy.pt (None for other files)."""
        try:
            return kind(getattr(self.module, name)())
        except (AttributeError, RuntimeError):
            return None

    def __call__(self, obs) -> np.ndarray:
        x = np.asarray(obs, dtype=np.float32)
        single = x.ndim == 1
        if single:
            x = x[None, :]
        if x.ndim != 2 or (self.obs_dim is not None and x.shape[1] != self.obs_dim):
            raise ValueError(f"observations have shape {np.asarray(obs).shape}, expected ({self.obs_dim},) "
                             f"or (B, {self.obs_dim})")
        with self._torch.no_grad():
            a = self.module(self._torch.from_numpy(np.ascontiguousarray(x))).numpy().astype(np.float32)
        return a[0] if single else a

    def __repr__(self) -> str:
        return f"brisa.Policy({self.path!r}, env={self.env_id}, obs_dim={self.obs_dim}, act_dim={self.act_dim})"


def load_policy(path: str) -> Policy:
    """Loads a TorchScript policy (brisa train's policy.pt or any file with
    the same convention: float32 [B, obs_dim] -> [B, act_dim])."""
    return Policy(path)
