"""The public import paths of earlier releases keep working, or name the new home."""

import importlib

import pytest

OLD = [
    ("asn", "PlantError", "asn.core.plant"),
    ("asn.plant", "Plant", "asn.core.plant"),
    ("asn.plant", "CartesianManipulator", "asn.core.plant"),
    ("asn.plant", "PlantError", "asn.core.plant"),
    ("asn.remote", "connect", "asn.plants.remote"),
    ("asn.core.fixedpoint", "star_slash", "asn.cells.scalar"),
    ("asn.core.fixedpoint", "Random", "asn.cells.scalar"),
    ("asn.core.fixedpoint", "N_STATES", "asn.cells.scalar"),
    ("asn.batch", "Batch", "asn.batch.batch"),
    ("asn.batch", "CHUNK", "asn.batch.lane1982"),
    ("asn.batch", "N_STATES", "asn.cells.scalar"),
    ("asn.batch", "RECORDABLE", "asn.batch.arrays"),
    ("asn.batch", "gauss_table", "asn.cells.tables"),
    ("asn.batch", "spread_table", "asn.cells.tables"),
    ("asn.batch", "exactness", "asn.batch.arrays"),
    ("asn.batch", "c_float_exact", "asn.batch.arrays"),
    ("asn.batch", "star_slash", "asn.cells.arrays"),
    ("asn.batch.arrays", "dist_table", "asn.cells.tables"),
    ("asn.batch.arrays", "cell_gauss_table", "asn.cells.tables"),
    ("asn.batch.arrays", "wrap", "asn.cells.arrays"),
    ("asn.batch.arrays", "cell_array", "asn.cells.arrays"),
    ("asn.batch.arrays", "clamp", "asn.cells.arrays"),
    ("asn.batch.arrays", "star_e", "asn.cells.arrays"),
    ("asn.core.machine", "Machine", "asn.core.machine"),
    ("asn.core.machine", "VARIABLES", "asn.core.persistence"),
]


@pytest.mark.parametrize("module, name, home", OLD)
def test_an_old_name_is_the_new_one(module, name, home):
    old = getattr(importlib.import_module(module), name)
    assert old is getattr(importlib.import_module(home), name)


@pytest.mark.parametrize("name", ["Batch", "GeneralBatch", "engine"])
def test_the_batch_s_old_module_names_its_new_home(name):
    general = importlib.import_module("asn.batch.general")
    with pytest.raises(ImportError, match=r"asn\.batch\.(Batch|engine) \(module asn\.batch\.batch\)"):
        getattr(general, name)


def test_every_name_the_old_fixedpoint_had_is_there():
    old = importlib.import_module("asn.core.fixedpoint")
    new = importlib.import_module("asn.cells.scalar")
    assert set(old.__all__) == set(new.__all__)
    assert all(getattr(old, name) is getattr(new, name) for name in new.__all__)


def test_the_moved_test_oracle_names_its_new_home():
    recover = importlib.import_module("asn.appendix.recover")
    with pytest.raises(AttributeError, match="tests/support/recover.py"):
        recover.recover_rnd_scalar  # noqa: B018


@pytest.mark.parametrize("module", ["asn.batch", "asn.appendix.recover"])
def test_an_unknown_name_is_still_an_attribute_error(module):
    with pytest.raises(AttributeError, match="no attribute 'nothing_here'"):
        importlib.import_module(module).nothing_here  # noqa: B018
