"""The import rules of docs/design.md §1, read from the source: packages import only up the tree,
nothing imports `train`, sim_check's perception and planning halves do not import each other, and
no library module imports a command-line module."""

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
ALLOWED = {
    "gtd": {"gtd"},
    "models": {"gtd", "models"},
    "eval": {"gtd", "models", "eval"},
    "train": {"gtd", "models", "eval", "train"},
    "sim_check": {"gtd", "models", "sim_check"},
    "annotate": {"gtd", "models", "annotate"},
}
# modules that are a command's entry point (a `main`), which library code must not import
CLI_MODULES = {
    "gtd.cli",
    "gtd.synth",
    "models.export",
    "train.train",
    "eval.cli",
    "sim_check.vision.analyze",
    "sim_check.experiment",
    "annotate.server",
}


def imported_modules(path: Path) -> set[str]:
    """Every absolute module name a file imports (at any depth, including lazy imports)."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
    return names


def module_name(path: Path) -> str:
    return ".".join(path.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__")


SOURCES = sorted(p for pkg in ALLOWED for p in (ROOT / pkg).rglob("*.py"))


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(ROOT)))
def test_imports_follow_the_tree(path: Path) -> None:
    name = module_name(path)
    package = name.split(".")[0]
    ours = {m for m in imported_modules(path) if m.split(".")[0] in ALLOWED}
    assert {m.split(".")[0] for m in ours} <= ALLOWED[package], f"{name} imports {sorted(ours)}"
    half = name.split(".")[:2]
    if half == ["sim_check", "vision"]:
        assert not any(m.startswith("sim_check.grasp") for m in ours), name
    if half == ["sim_check", "grasp"]:
        assert not any(m.startswith("sim_check.vision") for m in ours), name
    if name not in CLI_MODULES:
        assert not (ours & CLI_MODULES - {name}), f"{name} imports {sorted(ours & CLI_MODULES)}"


def test_the_rules_see_every_package() -> None:
    assert {module_name(p).split(".")[0] for p in SOURCES} == set(ALLOWED)
    assert {"sim_check.grasp.ours", "sim_check.trial"} <= {module_name(p) for p in SOURCES}
