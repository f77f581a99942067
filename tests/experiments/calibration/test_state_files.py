"""``calibrate``'s state folder read back on a resumed run: a corrupt, edited or misplaced file is one
line naming it (a CalibrationStateError, exit code 2), never a JSONDecodeError, KeyError or TypeError
traceback from deep inside the search (issue 24)."""

from __future__ import annotations

import json

import pytest

from experiments.calibration.objective import PARAMETERS
from experiments.calibration.search import CalibrationStateError, check_setup, load_trials
from recognizer.errors import UserError

GOOD = {"number": 0, "params": {p.name: (p.low + p.high) / 2 for p in PARAMETERS}, "value": 1.5, "seconds": 2.0,
        "optuna_system_attrs": {}}


def _state(tmp_path, **files):
    (tmp_path / "trials").mkdir()
    for name, text in files.items():
        (tmp_path / "trials" / name.replace("_", ".")).write_text(text)
    return tmp_path


def _edit(**change):
    return json.dumps({**GOOD, **change})


@pytest.mark.parametrize("files, words", [
    ({"00000_json": '{"number": 0, "par'}, "JSONDecodeError"),
    ({"00000_json": "[]"}, "a JSON list, not an object"),
    ({"00000_json": "{}"}, "number None is not the file's 00000"),
    ({"00000_json": _edit(number=10 ** 9)}, "number 1000000000 is not the file's 00000"),
    ({"00000_json": _edit(number=True)}, "number True"),
    ({"00000_json": _edit(params={"tau": 1.0})}, "params are not the searched"),
    ({"00000_json": _edit(params={**GOOD["params"], "tau": "x"})}, "params.tau = 'x' is not a number in"),
    ({"00000_json": _edit(params={**GOOD["params"], "tau": 99})}, "params.tau = 99 is not a number in"),
    ({"00000_json": _edit(value="nan")}, "value 'nan' is neither a finite number nor null"),
    ({"00000_json": _edit(value=float("inf"))}, "value inf"),
    ({"00000_json": _edit(optuna_system_attrs=[1])}, "optuna_system_attrs is not an object"),
    ({"00000_json": _edit(), "0_json": _edit()}, "trial 0 is also in"),
])
def test_a_bad_trial_file_is_named(tmp_path, files, words):
    state = _state(tmp_path, **files)
    with pytest.raises(CalibrationStateError, match="not a trial file of calibrate") as e:
        load_trials(state, PARAMETERS)
    msg = str(e.value)
    assert words in msg and "\n" not in msg and "delete it to run that trial again" in msg, msg
    assert isinstance(e.value, UserError)


def test_a_trial_file_that_is_a_folder_is_named(tmp_path):
    state = _state(tmp_path, **{"00000_json": _edit()})
    (state / "trials" / "00001.json").mkdir()
    with pytest.raises(CalibrationStateError, match=r"00001\.json: not a trial file of calibrate \(IsADirectoryError"):
        load_trials(state, PARAMETERS)


def test_good_trials_load_in_number_order(tmp_path):
    state = _state(tmp_path, **{"00001_json": _edit(number=1, value=None), "00000_json": _edit()})
    trials = load_trials(state, PARAMETERS)
    assert [t.number for t in trials] == [0, 1] and trials[0].value == 1.5 and trials[1].value is None


@pytest.mark.parametrize("text, words", [("{", "JSONDecodeError"), ("[]", "a JSON list, not an object"),
                                         ('"x"', "a JSON str, not an object"), (None, "IsADirectoryError")])
def test_a_bad_setup_file_is_named(tmp_path, text, words):
    if text is None:
        (tmp_path / "setup.json").mkdir()
    else:
        (tmp_path / "setup.json").write_text(text)
    with pytest.raises(CalibrationStateError, match="setup.json: not a setup file of calibrate") as e:
        check_setup(tmp_path, {"scenario": "heckstrasse"})
    assert words in str(e.value) and f"delete {tmp_path}" in str(e.value)
