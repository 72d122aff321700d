"""Batch lives in asn.batch.batch; its old names there fail with a line naming the new one."""

import importlib

import pytest

import asn.batch
from asn.batch.batch import Batch, engine


def test_batch_and_engine_are_asn_batchs_from_their_own_module():
    assert asn.batch.Batch is Batch and asn.batch.engine is engine
    assert Batch.__module__ == "asn.batch.batch"


@pytest.mark.parametrize(
    "name, new", [("GeneralBatch", "Batch"), ("Batch", "Batch"), ("engine", "engine")]
)
def test_the_old_names_in_the_lanes_module_name_the_new_one(name, new):
    general = importlib.import_module("asn.batch.general")
    with pytest.raises(
        ImportError, match=rf"^asn\.batch\.general\.{name} has moved: use asn\.batch\.{new} "
    ):
        getattr(general, name)
    with pytest.raises(AttributeError, match="has no attribute 'Nothing'"):
        general.Nothing  # noqa: B018


def test_a_lane_reaches_the_batchs_arrays_by_their_public_name():
    b = Batch([1, 2], joints=2)
    assert b.array("y") is b.array("y") and b.array("y").shape == (2, 2)
    b.array("y")[:] = 100
    assert b.y.tolist() == [[100, 100], [100, 100]]
