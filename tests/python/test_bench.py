"""python3 -m brisa.bench: the figure `brisa bench` reports, and its task overrides."""
import json
import subprocess
import sys

import pytest

from brisa import bench


def test_measure_passes_the_overrides_to_the_env():
    assert bench.measure("Eboat63-v0", 2, 1, 0.05) > 0
    assert bench.measure("Eboat63-v0", 2, 1, 0.05, {"physics_dt_s": 0.02}) > 0
    with pytest.raises(ValueError, match="no_such_key"):
        bench.measure("Eboat63-v0", 2, 1, 0.05, {"no_such_key": 1})


def test_command_line_prints_one_json_object_with_the_overrides():
    out = subprocess.run([sys.executable, "-m", "brisa.bench", "--num-envs", "2", "--threads", "1", "--seconds",
                          "0.05", "--overrides", '{"physics_dt_s": 0.02}'], capture_output=True, text=True,
                         check=True).stdout
    d = json.loads(out)
    assert d["task"] == "Eboat63-v0" and d["num_envs"] == 2 and d["threads"] == 1
    assert d["overrides"] == {"physics_dt_s": 0.02} and d["steps_per_s"] > 0


@pytest.mark.parametrize("text, code, message", [
    ("[1]", 2, "must be a JSON object"),
    ("{physics_dt_s: 0.02}", 2, "not JSON"),
    ('{"num_threads": 1}', 2, "use --threads"),
    ('{"seed": 5}', 2, "seed is not a task-file key"),  # it was taken as make_vec's seed
    ('{"num_envs": 3}', 2, "use --num-envs"),  # make_vec's own arguments: a TypeError before
    ('{"task_id": "x"}', 2, "use --task"),
    ('{"no_such_key": 1}', 3, "no_such_key"),
])
def test_bad_overrides_are_clear_errors(text, code, message):
    r = subprocess.run([sys.executable, "-m", "brisa.bench", "--seconds", "0.05", "--overrides", text],
                       capture_output=True, text=True)
    assert r.returncode == code and message in r.stderr and "Traceback" not in r.stderr
