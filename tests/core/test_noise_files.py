"""SAVE and RESTORE of a machine with noise="independent": the stream carries on.

The file holds the stream's key and count ("stream"); a restored machine
draws what the saved one would have drawn. A file's "stream" is checked
like every other field.
"""

import json

import pytest

from asn import Machine
from asn.core.state import StateFileError

OPTIONS = {"arithmetic": "float", "noise": "independent"}


def _learned(steps: int) -> Machine:
    m = Machine(1234, **OPTIONS)
    m.move_to(10, 10, 10)
    m.init()
    m.steps(steps)
    return m


def test_a_restored_machine_draws_on_where_it_left_off():
    saved = _learned(40)
    data = json.loads(json.dumps(saved.to_dict()))
    assert data["stream"] == {"key": saved.random.key, "count": 40 * 3}
    restored = Machine.from_dict(data)
    saved.steps(25)
    restored.steps(25)
    assert restored.network.w == saved.network.w
    assert restored.last_position == saved.last_position
    assert (restored.rnd, restored.random.count) == (saved.rnd, saved.random.count)


def test_the_listings_noise_writes_no_stream():
    m = Machine(1234, arithmetic="float")
    assert "stream" not in m.to_dict()


def _file(**changes):
    data = _learned(2).to_dict()
    data.update(changes)
    return data


@pytest.mark.parametrize(
    "changes, message",
    [
        ({"stream": None}, "field 'stream' must hold the noise stream's key and count"),
        ({"stream": {"key": 1}}, "field 'stream' must name key, count"),
        ({"stream": {"key": -1, "count": 0}}, "field 'key' must be an integer in 0.."),
        ({"stream": {"key": 2**64, "count": 0}}, "field 'key' must be an integer in 0.."),
        ({"stream": {"key": 1, "count": -1}}, "field 'count' must be an integer in 0.."),
        ({"stream": {"key": 1, "count": 2**63}}, "field 'count' must be an integer in 0.."),
        ({"stream": {"key": 1, "count": 1.0}}, "field 'count' must be an integer in 0.."),
    ],
)
def test_a_bad_stream_is_refused(changes, message):
    with pytest.raises(StateFileError, match="^" + message):
        Machine.from_dict(_file(**changes))


def test_a_stream_without_its_noise_is_refused():
    data = Machine(1234, arithmetic="float").to_dict()
    data["stream"] = {"key": 1, "count": 0}
    with pytest.raises(StateFileError, match="^field 'stream' needs noise='independent'$"):
        Machine.from_dict(data)


def test_a_missing_stream_is_refused():
    data = _file()
    del data["stream"]
    with pytest.raises(StateFileError, match="^field 'stream' must hold"):
        Machine.from_dict(data)


@pytest.mark.parametrize("key, count", [(2**64 - 1, 0), (0, 2**63 - 1), (5, 0)])
def test_a_stream_at_its_bounds_is_taken(key, count):
    m = Machine.from_dict(_file(stream={"key": key, "count": count}))
    assert (m.random.key, m.random.count) == (key, count)
