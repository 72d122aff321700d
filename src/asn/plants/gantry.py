"""A three-axis Cartesian gantry in MuJoCo: the arm the report never got.

Not in the listing; it implements block 313-314's plant words (SENSE, ACT,
EVAL, MOVE-TO, !GOAL, STEPSIZE) on a physical simulation instead of the
report's crude one. Three carriages with mass ride prismatic joints with
friction and damping (X carries Y carries Z; Z lifts against gravity),
each driven by a position servo with a force limit. An encoder reports
each joint in counts of COUNT metres (1 mm); the distance encoder is the
listing's (sum of `DUP 1 */` squares in 16-bit cells) on those counts.
ACT moves each servo's set point by `move * STEPSIZE` counts and waits
SETTLE seconds of simulated time; MOVE-TO sets the set points and waits
until the carriages have stopped near them. A set point beyond the
travel is refused before any servo is told.

MuJoCo is the optional extra `asn[gantry]` (`pip install 'asn[gantry]'`),
imported only when a Gantry is built.
"""

from __future__ import annotations

import copy
import io
import os
import struct
import zlib
from collections.abc import Sequence

from asn.cells import add, cell, star_slash, sub
from asn.core.plant import Joints, PlantError, axis_cells

COUNT = 0.001
"""Metres per encoder count (and per joint unit)."""
TRAVEL = 0.150
"""Each carriage's travel either side of its centre, in metres (150 counts)."""
SETTLE = 0.1
"""Seconds of simulated time an ACT waits for the servos."""
MOVE_SETTLE = 5.0
"""The longest a MOVE-TO may take to come to rest, in simulated seconds."""
TIMESTEP = 0.002

MODEL = """
<mujoco model="asn-gantry">
  <option timestep="{timestep}" gravity="0 0 -9.81">
    <flag contact="disable"/>  <!-- no geom collides (contype 0): no collision pass -->
  </option>
  <default>
    <joint type="slide" damping="{damping}" frictionloss="{friction}"
           limited="true" range="-{travel} {travel}"/>
    <position kp="{kp}" forcelimited="true" forcerange="-{force} {force}"/>
    <geom contype="0" conaffinity="0"/>
  </default>
  <worldbody>
    <light pos="0 -0.6 1.2" dir="0 0.4 -1"/>
    <geom name="bed" type="box" size="0.25 0.25 0.01" pos="0 0 -0.21" rgba=".3 .3 .35 1"/>
    <geom name="rail-left" type="box" size="0.2 0.012 0.012" pos="0 -0.2 0.2" rgba=".6 .6 .6 1"/>
    <geom name="rail-right" type="box" size="0.2 0.012 0.012" pos="0 0.2 0.2" rgba=".6 .6 .6 1"/>
    <body name="x-carriage" pos="0 0 0.2">
      <joint name="x" axis="1 0 0"/>
      <geom type="box" size="0.02 0.22 0.015" mass="{mass_x}" rgba=".8 .3 .2 1"/>
      <body name="y-carriage" pos="0 0 -0.03">
        <joint name="y" axis="0 1 0"/>
        <geom type="box" size="0.03 0.03 0.015" mass="{mass_y}" rgba=".2 .5 .8 1"/>
        <body name="z-carriage" pos="0 0 -0.12">
          <joint name="z" axis="0 0 1"/>
          <geom type="capsule" size="0.008 0.1" mass="{mass_z}" rgba=".9 .8 .2 1"/>
          <site name="tool" pos="0 0 -0.1" size="0.01"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="servo-x" joint="x"/>
    <position name="servo-y" joint="y"/>
    <position name="servo-z" joint="z"/>
  </actuator>
</mujoco>
"""

PHYSICS = dict(
    timestep=TIMESTEP,
    damping=300.0,
    friction=2.0,
    kp=20000.0,
    force=80.0,
    mass_x=2.0,
    mass_y=1.0,
    mass_z=0.5,
    travel=TRAVEL,
)
"""The gantry's physical constants: SI units (N/m, N, N s/m, kg, m)."""


class NeedsMuJoCo(PlantError):
    """MuJoCo (the asn[gantry] extra) is not installed."""


def _mujoco():
    if not os.environ.get("DISPLAY"):
        os.environ.setdefault("MUJOCO_GL", "egl")  # no window system: render offscreen
    try:
        import mujoco
    except ImportError:
        raise NeedsMuJoCo("the gantry needs MuJoCo: pip install 'asn[gantry]'") from None
    return mujoco


class Gantry:
    """The MuJoCo gantry as a Plant; deterministic for the same calls."""

    def __init__(
        self,
        position: Sequence[int] = (0, 0, 0),
        goal: Sequence[int] = (0, 0, 0),
        stepsize: int = 1,
        *,
        settle: float = SETTLE,
        **physics: float,
    ):
        mujoco = self._mj = _mujoco()
        unknown = set(physics) - set(PHYSICS)
        if unknown:
            raise ValueError(f"unknown gantry constant {sorted(unknown)[0]}")
        self.physics = {**PHYSICS, **physics}
        self.model = mujoco.MjModel.from_xml_string(MODEL.format(**self.physics))
        self._limit = round(self.physics["travel"] / COUNT)
        self._timestep = float(self.model.opt.timestep)
        self.data = mujoco.MjData(self.model)
        self.settle = float(settle)
        self.goal = tuple(cell(int(g)) for g in goal)
        self.stepsize = stepsize
        self.setpoint = [0, 0, 0]
        self.trail: list[tuple[float, float, float]] = []
        self._place(position)

    def copy(self) -> Gantry:
        """A gantry in the same state, moving on its own from here (the model shared,
        the simulation's data copied whole)."""
        twin = object.__new__(Gantry)
        twin.__dict__.update(self.__dict__)
        twin.data = copy.copy(self.data)
        twin.setpoint = list(self.setpoint)
        twin.trail = list(self.trail)
        return twin

    @property
    def data(self):
        """The simulation's state (mujoco.MjData)."""
        return self._data

    @data.setter
    def data(self, value) -> None:
        self._data = value
        self._qpos, self._ctrl, self._tool = value.qpos, value.ctrl, value.site_xpos

    @property
    def stepsize(self) -> int:
        return self._stepsize

    @stepsize.setter
    def stepsize(self, value: int) -> None:
        self._stepsize = cell(int(value))

    # -- the Plant protocol -------------------------------------------------
    def sense(self) -> Joints:
        """The encoders: each joint in counts, to the nearest."""
        x, y, z = self._qpos[:3].tolist()
        return (cell(round(x / COUNT)), cell(round(y / COUNT)), cell(round(z / COUNT)))

    def act(self, moves: Sequence[int]) -> None:
        """Move each servo's set point by move * STEPSIZE counts; wait SETTLE."""
        if len(moves) != 3:
            raise PlantError(f"gantry: {len(moves)} moves for 3 joints")
        step = self._stepsize
        (x, y, z), (mx, my, mz) = self.setpoint, moves
        self._command([x + int(mx) * step, y + int(my) * step, z + int(mz) * step], "ACT")
        self._run(self.settle)

    def eval(self) -> int:
        """The distance encoder of block 313 on the encoder counts."""
        total = 0
        for p, g in zip(self.sense(), self.goal, strict=False):
            error = sub(p, g)
            total = add(total, star_slash(error, error, 1))
        return total

    def move_to(self, *joints: int) -> None:
        """Drive the carriages to the position and wait until they stop there."""
        self._command(list(axis_cells(joints, 3, "MOVE-TO")), "MOVE-TO")
        self._run_until_still()

    def set_goal(self, *goal: int) -> None:
        self.goal = axis_cells(goal, 3, "!GOAL")

    # -- the physics ------------------------------------------------------------
    def _command(self, target: list[int], word: str) -> None:
        limit = self._limit
        if max(target) > limit or -min(target) > limit:
            raise PlantError(
                f"gantry: {word} to {' '.join(map(str, target))} is beyond "
                f"the travel of +-{limit} counts; refused"
            )
        self.setpoint = target
        self._ctrl[:3] = [t * COUNT for t in target]

    def _run(self, seconds: float) -> None:
        """`seconds` of simulated time (at least one timestep), MuJoCo's steps in one call."""
        steps = max(1, round(seconds / self._timestep))
        self._mj.mj_step(self.model, self._data, nstep=steps)
        self.trail.append(tuple(self._tool[0].tolist()))

    def _run_until_still(self) -> None:
        waited = 0.0
        while waited < MOVE_SETTLE:
            self._run(0.05)
            waited += 0.05
            still = max(abs(v) for v in self.data.qvel[:3]) < 1e-4
            near = all(
                abs(q / COUNT - s) < 0.5
                for q, s in zip(self.data.qpos[:3], self.setpoint, strict=False)
            )
            if still and near:
                return
        raise PlantError(f"gantry: not at rest at {self.setpoint} after {MOVE_SETTLE:g} s")

    def _place(self, position: Sequence[int]) -> None:
        """Start at rest at `position` (a model reset, not a move)."""
        self._command([cell(int(p)) for p in position], "start")
        self.data.qpos[:3] = [p * COUNT for p in self.setpoint]
        self._mj.mj_forward(self.model, self.data)
        self._run_until_still()
        self.trail.clear()

    # -- a picture ----------------------------------------------------------------
    def picture(self, width: int = 640, height: int = 480) -> bytes:
        """A PNG of the gantry with its tool's trail (needs an OpenGL: MUJOCO_GL=egl)."""
        mujoco = self._mj
        try:
            renderer = mujoco.Renderer(self.model, height, width)
        except Exception as e:
            raise PlantError(
                f"gantry: cannot render ({type(e).__name__}); try MUJOCO_GL=egl or MUJOCO_GL=osmesa"
            ) from None
        camera = mujoco.MjvCamera()
        camera.lookat[:] = (0, 0, 0.0)
        camera.distance, camera.azimuth, camera.elevation = 1.1, 135, -25
        renderer.update_scene(self.data, camera)
        self._draw_trail(renderer.scene)
        pixels = renderer.render()
        renderer.close()
        return png_bytes(pixels)

    def save_picture(self, path, width: int = 640, height: int = 480) -> None:
        """Write :meth:`picture` to `path`, atomically."""
        from asn.files import atomic_write_bytes

        atomic_write_bytes(path, self.picture(width, height))

    def _draw_trail(self, scene) -> None:
        import numpy as np

        mujoco = self._mj
        for point in self.trail[-(scene.maxgeom - scene.ngeom) :]:
            geom = scene.geoms[scene.ngeom]
            mujoco.mjv_initGeom(
                geom,
                mujoco.mjtGeom.mjGEOM_SPHERE,
                np.array([0.003, 0, 0]),
                np.array(point),
                np.eye(3).flatten(),
                np.array([0.1, 0.9, 0.2, 1], "f4"),
            )
            scene.ngeom += 1


def png_bytes(pixels) -> bytes:
    """An RGB array (height, width, 3) of uint8 as PNG bytes (zlib, no filter).

    >>> png_bytes([[[255, 0, 0]]])[:8] == b"\\x89PNG\\r\\n\\x1a\\n"
    True
    """
    rows = [bytes([0]) + bytes(int(v) for pixel in row for v in pixel) for row in pixels]
    height, width = len(rows), (len(rows[0]) - 1) // 3

    def chunk(kind: bytes, body: bytes) -> bytes:
        crc = zlib.crc32(kind + body) & 0xFFFFFFFF
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", crc)

    out = io.BytesIO()
    out.write(b"\x89PNG\r\n\x1a\n")
    out.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
    out.write(chunk(b"IDAT", zlib.compress(b"".join(rows), 9)))
    out.write(chunk(b"IEND", b""))
    return out.getvalue()


def gantry_available() -> str | None:
    """None if MuJoCo imports; else the one-line reason."""
    try:
        _mujoco()
    except PlantError as e:
        return str(e)
    return None
