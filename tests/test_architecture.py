"""The import rules of the house and the one definition of each cell rule.

Read from the source (ast) of every module under src/asn: which room
imports which (core never imports batch; the library never imports the
command, the shell or the plots; the cells floor imports nothing else of
asn), and where the cell rules are written (the DIST, GAUSS and ramp
tables, the LCG, `*/`: in asn/cells alone). Each rule is also run on a
tree with a copy re-added, to show that it would fail.
"""

import ast
import functools
from pathlib import Path

import pytest

import asn

SRC = Path(asn.__file__).resolve().parent

# The names a table of the cells floor is defined under, old and new.
TABLE_NAMES = {
    "dist_table",
    "spread_table",
    "gauss_table",
    "gauss_by_state",
    "cell_gauss_table",
    "spread_packed",
    "ramp_tables",
    "_dist_tables",
    "_gauss_table",
    "_sense_tables",
}
LCG = {31421, 6927}  # RANDOM's multiplier and increment (block 303)
GAUSS_SPREAD = 122  # GAUSS's `122 100 */` (block 303)


def _modules() -> dict[str, str]:
    """Every module of the package: dotted name -> source."""
    found = {}
    for path in sorted(SRC.rglob("*.py")):
        parts = path.relative_to(SRC.parent).with_suffix("").parts
        if parts[-1] == "__init__":
            parts = parts[:-1]
        found[".".join(parts)] = path.read_text()
    return found


MODULES = _modules()


@functools.cache
def _tree(source: str) -> ast.Module:
    return ast.parse(source)


def _imports(source: str) -> set[str]:
    """The asn modules a source imports, anywhere in it (lazy imports included)."""
    names = set()
    for node in ast.walk(_tree(source)):
        if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module)
            names |= {f"{node.module}.{alias.name}" for alias in node.names}
        elif isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
    return {name for name in names if name == "asn" or name.startswith("asn.")}


def _room(module: str) -> str:
    """asn.core.machine -> asn.core; asn.plots -> asn.plots."""
    return ".".join(module.split(".")[:2])


def _within(name: str, room: str) -> bool:
    return name == room or name.startswith(room + ".")


def import_violations(modules: dict[str, str]) -> list[str]:
    """Every import that breaks a rule of the house, as 'module imports name'."""
    bad = []
    for module, source in modules.items():
        room = _room(module)
        for name in sorted(_imports(source)):
            if _within(name, _room(name)) and _room(name) == room:
                continue
            if room == "asn.core" and _within(name, "asn.batch"):
                bad.append(f"{module} imports {name} (core never imports batch)")
            outer = ("asn.commands", "asn.shell", "asn.plots")
            lib = room not in ("asn.commands", "asn.shell") and module != "asn.__main__"
            if lib and any(_within(name, o) for o in outer):
                bad.append(f"{module} imports {name} (the library never imports {_room(name)})")
            if room == "asn.cells" and name != "asn.cells" and not _within(name, "asn.cells"):
                bad.append(f"{module} imports {name} (the cells floor imports nothing of asn)")
            if room == "asn.cells" and name == "asn":
                bad.append(f"{module} imports asn (the cells floor imports nothing of asn)")
    return bad


def _is_truncation(node: ast.AST) -> bool:
    """`-(-t // d)`: the toward-zero division of `*/`, written out."""
    return (
        isinstance(node, ast.UnaryOp)
        and isinstance(node.op, ast.USub)
        and isinstance(node.operand, ast.BinOp)
        and isinstance(node.operand.op, ast.FloorDiv)
        and isinstance(node.operand.left, ast.UnaryOp)
        and isinstance(node.operand.left.op, ast.USub)
    )


def cell_rule_copies(modules: dict[str, str]) -> list[str]:
    """Every place outside asn.cells that writes a cell rule of its own."""
    bad = []
    for module, source in modules.items():
        if _within(module, "asn.cells") or module == "asn.core.fixedpoint":
            continue
        for node in ast.walk(_tree(source)):
            where = f"{module}:{getattr(node, 'lineno', '?')}"
            if isinstance(node, ast.FunctionDef) and node.name in TABLE_NAMES:
                bad.append(f"{where} defines the table {node.name}")
            elif isinstance(node, ast.FunctionDef) and node.name.startswith("star_slash"):
                bad.append(f"{where} defines {node.name}")
            elif isinstance(node, ast.Constant) and type(node.value) is int and node.value in LCG:
                bad.append(f"{where} writes RANDOM's constant {node.value}")
            elif isinstance(node, ast.Attribute) and node.attr in ("MULTIPLIER", "INCREMENT"):
                bad.append(f"{where} steps the LCG ({node.attr})")
            elif isinstance(node, ast.Constant) and node.value == GAUSS_SPREAD:
                bad.append(f"{where} writes GAUSS's 122 100 */")
            elif _is_truncation(node):
                bad.append(f"{where} writes `*/`'s division toward zero")
    return bad


def definitions(modules: dict[str, str], name: str) -> list[str]:
    """The modules that define a function of this name."""
    return sorted(
        module
        for module, source in modules.items()
        for node in ast.walk(_tree(source))
        if isinstance(node, ast.FunctionDef) and node.name == name
    )


# == the house as it is ===========================================================


def test_every_module_keeps_the_import_rules():
    assert import_violations(MODULES) == []


def test_no_cell_rule_is_written_outside_the_cells_floor():
    assert cell_rule_copies(MODULES) == []


@pytest.mark.parametrize(
    "name, homes",
    [
        ("star_slash", ["asn.cells.arrays", "asn.cells.scalar"]),  # one scalar, one array
        ("star_e", ["asn.cells.arrays", "asn.cells.scalar"]),
        ("star_slash_mod", ["asn.cells.scalar"]),
        ("star_slash_signed", ["asn.cells.scalar"]),
        ("cell", ["asn.cells.scalar"]),
        ("clamp", ["asn.cells.arrays", "asn.cells.scalar"]),
        ("dist_table", ["asn.cells.tables"]),
        ("gauss_by_state", ["asn.cells.tables"]),
        ("gauss_table", ["asn.cells.tables"]),
        ("spread_table", ["asn.cells.tables"]),
        ("cell_gauss_table", ["asn.cells.tables"]),
        ("ramp_tables", ["asn.cells.tables"]),
    ],
)
def test_each_cell_rule_is_defined_once_per_form(name, homes):
    assert definitions(MODULES, name) == homes


def test_the_rooms_named_exist():
    """The rules above read real rooms (a renamed room would pass them vacuously)."""
    rooms = {_room(m) for m in MODULES}
    assert {"asn.cells", "asn.core", "asn.batch", "asn.commands", "asn.shell", "asn.plots"} <= rooms
    assert len([m for m in MODULES if _within(m, "asn.core")]) >= 10


# == a copy re-added is caught ======================================================

COPIES = [
    (  # fastpath's old DIST table
        "asn.core.dist",
        "import numpy as np\n"
        "def _dist_tables():\n"
        "    state = np.arange(65536)\n"
        "    for _ in range(8):\n"
        "        state = (state * 31421 + 6927) & 0xFFFF\n",
    ),
    (  # the LCG stepped through Random's constants
        "asn.batch.extra",
        "from asn.cells import Random\n"
        "def step(s):\n"
        "    return (s * Random.MULTIPLIER + Random.INCREMENT) & 0xFFFF\n",
    ),
    (  # GAUSS written out
        "asn.gym.noise",
        "from asn.cells import star_slash\n"
        "def noise(d, std):\n"
        "    return star_slash(star_slash(d - 400, 122, 100), std, 100)\n",
    ),
    (  # an inline scalar `*/`
        "asn.core.net",
        "def term(w, x):\n    t = w * x\n    return t // 100 if t >= 0 else -(-t // 100)\n",
    ),
    ("asn.pole.mine", "def star_slash(a, b, c):\n    return a * b // c\n"),
    ("asn.batch.more", "def gauss_table(std):\n    return None\n"),
]


@pytest.mark.parametrize("module, source", COPIES, ids=[m for m, _ in COPIES])
def test_a_copied_cell_rule_would_fail(module, source):
    assert cell_rule_copies({**MODULES, module: source}) != []


IMPORTS = [
    ("asn.core.extra", "from asn.batch import arrays\n"),
    ("asn.core.lazy", "def f():\n    import asn.batch.general\n"),
    ("asn.census.show", "from asn.plots import figure\n"),
    ("asn.batch.tell", "from asn import commands\n"),
    ("asn.words.prompt", "import asn.shell.repl\n"),
    ("asn.cells.more", "from asn.core.config import Config\n"),
    ("asn.cells.top", "import asn\n"),
]


@pytest.mark.parametrize("module, source", IMPORTS, ids=[m for m, _ in IMPORTS])
def test_a_forbidden_import_would_fail(module, source):
    assert import_violations({**MODULES, module: source}) != []


def test_the_command_and_the_shell_may_import_each_other_and_the_plots():
    allowed = {
        "asn.commands.extra": "from asn.shell import repl\nfrom asn import plots\n",
        "asn.shell.extra": "from asn.commands import main\n",
        "asn.__main__": "from asn.commands import main\n",
    }
    assert import_violations(allowed) == []


# == the floors: every arrow points down ============================================

# Each room's floor (ARCHITECTURE.md draws them). A room imports only rooms
# on floors below its own, so no arrow runs back up and no package cycle can
# form. The faces (asn, asn.plant, asn.remote) re-export names for users.
FLOORS = {
    "asn.cells": 0,
    "asn.files": 0,
    "asn.progress": 0,
    "asn.core": 1,
    "asn.forth": 1,
    "asn.pole": 1,
    "asn.batch": 2,
    "asn.words": 2,
    "asn.plants": 2,
    "asn.plant": 2,
    "asn.census": 3,
    "asn.gym": 3,
    "asn.appendix": 3,
    "asn.remote": 3,
    "asn.experiments": 4,
    "asn": 4,
    "asn.plots": 5,
    "asn.shell": 5,
    "asn.commands": 6,
    "asn.__main__": 7,
}


def upward_imports(modules: dict[str, str]) -> list[str]:
    """Every import of a room on the same floor or above, as 'module imports name'."""
    bad = []
    for module, source in modules.items():
        room = _room(module)
        for name in sorted(_imports(source)):
            target = _room(name)
            if target == room or name == "asn.__version__":
                continue
            if room not in FLOORS or target not in FLOORS:
                bad.append(f"{module} imports {name} (a room with no floor: add it to FLOORS)")
            elif FLOORS[target] >= FLOORS[room]:
                bad.append(f"{module} imports {name} (floor {FLOORS[target]} from {FLOORS[room]})")
    return bad


def test_every_import_points_down_a_floor():
    assert upward_imports(MODULES) == []


def test_every_room_has_a_floor():
    assert {_room(m) for m in MODULES} == set(FLOORS)


UPWARD = [
    ("asn.cells.up", "from asn.core import config\n"),  # ground imports floor 1
    ("asn.core.side", "from asn.forth import memory\n"),  # same floor
    ("asn.experiments.back", "def f():\n    from asn.shell import repl\n"),
    ("asn.newroom", "from asn.core import config\n"),  # a room with no floor
]


@pytest.mark.parametrize("module, source", UPWARD, ids=[m for m, _ in UPWARD])
def test_an_upward_import_would_fail(module, source):
    assert upward_imports({**MODULES, module: source}) != []
