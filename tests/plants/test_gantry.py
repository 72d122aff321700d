"""The MuJoCo gantry keeps the Plant contract (run when mujoco is installed)."""

import os

import pytest

if not os.environ.get("DISPLAY"):
    os.environ.setdefault("MUJOCO_GL", "egl")  # headless rendering, as asn.plants.gantry does
mujoco = pytest.importorskip("mujoco")

from asn import CartesianManipulator, Machine, Plant  # noqa: E402
from asn.core.plant import PlantError  # noqa: E402
from asn.plants.gantry import COUNT, Gantry, png_bytes  # noqa: E402
from asn.plants.remote import PlantServer, connect  # noqa: E402


def _session(plant, steps):
    m = Machine(plant=plant)
    m.r = 13
    m.move_to(10, 10, 10)
    m.init()
    trajectory = []
    for _ in range(steps):
        m.step()
        trajectory.append(m.position)
    return m, trajectory


def test_the_gantry_is_a_plant():
    g = Gantry()
    assert isinstance(g, Plant)
    assert g.sense() == (0, 0, 0) and g.goal == (0, 0, 0) and g.stepsize == 1


def test_move_to_drives_the_carriages_and_the_encoders_read_counts():
    g = Gantry()
    g.move_to(10, -20, 30)
    assert g.sense() == (10, -20, 30)
    assert [round(q / COUNT, 1) for q in g.data.qpos[:3]][:2] == [10.0, -20.0]
    assert g.data.qpos[2] < 30 * COUNT  # Z sags a little under gravity
    assert g.eval() == 10**2 + 20**2 + 30**2


@pytest.mark.parametrize(
    "moves, stepsize, expected",
    [
        ((1, 0, -1), 1, (11, 10, 9)),
        ((-1, -1, -1), 1, (9, 9, 9)),
        ((1, 1, 1), 3, (13, 13, 13)),
        ((0, 0, 0), 5, (10, 10, 10)),
    ],
)
def test_act_moves_the_set_point_by_stepsize_counts(moves, stepsize, expected):
    g = Gantry(position=(10, 10, 10), stepsize=stepsize)
    g.act(moves)
    assert g.setpoint == list(expected)
    assert g.sense() == expected


def test_the_distance_encoder_and_the_goal():
    g = Gantry(position=(5, -5, 0))
    assert g.eval() == 50
    g.set_goal(5, -5, 0)
    assert g.eval() == 0
    g.set_goal(-150, 150, 0)
    assert g.eval() == 155**2 + 155**2 - 65536  # wraps as the listing does


def test_beyond_the_travel_is_refused_and_nothing_moves():
    g = Gantry(position=(149, 0, 0))
    before = list(g.data.ctrl[:3])
    with pytest.raises(
        PlantError,
        match=r"gantry: ACT to 151 0 0 is beyond the travel "
        r"of \+-150 counts; refused",
    ):
        g.act((2, 0, 0))
    assert list(g.data.ctrl[:3]) == before and g.setpoint == [149, 0, 0]
    with pytest.raises(PlantError, match="MOVE-TO to 0 0 -151 is beyond the travel"):
        g.move_to(0, 0, -151)
    with pytest.raises(PlantError, match="2 moves for 3 joints"):
        g.act((1, 1))


def test_unknown_physics_is_refused():
    with pytest.raises(ValueError, match="unknown gantry constant stiffness"):
        Gantry(stiffness=3)


def test_the_gantry_is_deterministic():
    first = _session(Gantry(), 150)[1]
    second = _session(Gantry(), 150)[1]
    assert first == second


def test_with_the_default_settling_the_servos_track_every_step():
    g = Gantry()
    m, trajectory = _session(g, 300)
    assert list(m.position) == g.setpoint  # within half a count of the set point
    local, expected = _session(CartesianManipulator(), 300)
    assert trajectory == expected  # so the crude arm's session follows
    assert (m.weights == local.weights).all()


def test_too_short_a_settling_time_lets_the_carriages_lag():
    g = Gantry(settle=0.004)
    g.move_to(0, 0, 0)
    lags = 0
    for _ in range(20):
        g.act((1, 1, 1))
        lags += list(g.sense()) != g.setpoint
    assert lags > 0
    assert g.sense() != (20, 20, 20) or lags


def test_the_gantry_served_over_tcp_runs_as_the_local_gantry():
    with PlantServer(Gantry()) as server, connect(server.url) as arm:
        remote = _session(arm, 120)
    local = _session(Gantry(), 120)
    assert remote[1] == local[1]
    assert (remote[0].weights == local[0].weights).all()


def test_png_bytes_is_a_png():
    data = png_bytes([[[255, 0, 0], [0, 255, 0]], [[0, 0, 255], [9, 9, 9]]])
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert data[12:16] == b"IHDR" and data[16:24] == (2).to_bytes(4, "big") * 2


def test_a_picture_of_the_gantry_and_its_trail():
    g = Gantry()
    _session(g, 100)
    assert len(g.trail) >= 100
    try:
        data = g.picture(160, 120)
    except PlantError as e:
        pytest.skip(str(e))
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 1000


def test_no_geom_collides_so_the_collision_pass_is_off():
    g = Gantry()
    assert not g.model.geom_contype.any() and not g.model.geom_conaffinity.any()
    assert g.model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT


def test_act_and_sense_follow_the_simulation_the_gantry_holds():
    g, other = Gantry(), Gantry()
    other.move_to(5, -5, 7)
    g.data = other.data  # SENSE and ACT read and drive the new data, not the old
    assert g.sense() == (5, -5, 7)
    g.setpoint = [5, -5, 7]
    g.act((1, 1, -1))
    assert other.data.ctrl.tolist() == [6 * COUNT, -4 * COUNT, 6 * COUNT]
    assert len(g.trail) == 1 and g.trail[0] == tuple(other.data.site_xpos[0].tolist())


@pytest.mark.parametrize(
    "settle, steps", [(0.1, 50), (0.025, 12), (0.005, 2), (0.003, 2), (0.002, 1), (0.0001, 1)]
)
def test_an_act_waits_its_settling_time_in_mujoco_steps(settle, steps):
    g = Gantry(settle=settle)
    before = g.data.time
    g.act((0, 0, 0))
    assert round((g.data.time - before) / 0.002) == steps
