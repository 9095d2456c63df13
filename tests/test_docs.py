"""The documentation is checked like code: its console examples run, its numbers have sources.

- Every ```console block in docs/*.md and README.md is executed (see `test_console_example`) and
  its output compared with what the page shows, as sphinx doctest and pytest-console-scripts do.
- Every number on docs/results.md appears in a stored output under docs/results that the same
  table row, paragraph or section links to (`test_results_numbers_have_sources`).
- Stored outputs are the ones the pages cite, each with its command and code version; the API
  reference covers every module; pages carry no tracker vocabulary.

The rules for writing examples are on docs/development.md ("Examples that run").
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import stat
import subprocess
import sys
import tomllib
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
RESULTS = DOCS / "results"


def doc_pages() -> list[Path]:
    """The hand-written pages: README.md and docs/**/*.md outside the stored outputs and the API stubs."""
    pages = [ROOT / "README.md"]
    pages += sorted(
        p
        for p in DOCS.rglob("*.md")
        if RESULTS not in p.parents and (DOCS / "api") not in p.parents
    )
    return pages


# ----------------------------------------------------------------------------------------------
# console examples

FENCE = re.compile(r"^```console[^\n]*\n(.*?)^```", re.S | re.M)


@dataclass(frozen=True)
class Example:
    """One ```console block: its commands, each with the output lines the page shows."""

    page: Path
    line: int
    steps: tuple[tuple[str, tuple[str, ...]], ...]

    @property
    def id(self) -> str:
        return f"{self.page.relative_to(ROOT)}:{self.line}"


def parse_console(text: str) -> list[tuple[str, tuple[str, ...]]]:
    """`$ ` lines are commands (a trailing backslash continues one); the lines below, its output."""
    steps: list[tuple[str, list[str]]] = []
    lines = iter(text.splitlines())
    for line in lines:
        if line.startswith("$ "):
            command = line[2:]
            while command.endswith("\\"):
                command = command[:-1] + " " + next(lines, "").strip()
            steps.append((command, []))
        elif steps:
            steps[-1][1].append(line)
        elif line.strip():
            raise ValueError(f"output before the first `$ ` command: {line!r}")
    return [(c, tuple(out)) for c, out in steps]


def collect_examples() -> list[Example]:
    examples = []
    for page in doc_pages():
        text = page.read_text(encoding="utf-8")
        for m in FENCE.finditer(text):
            line = text.count("\n", 0, m.start()) + 1
            examples.append(Example(page, line, tuple(parse_console(m.group(1)))))
    return examples


def line_matches(expected: str, actual: str) -> bool:
    """`...` inside an expected line stands for any text (doctest's ELLIPSIS)."""
    if "..." not in expected:
        return expected == actual
    pattern = ".*".join(re.escape(part) for part in expected.split("..."))
    return re.fullmatch(pattern, actual) is not None


def output_matches(expected: list[str], actual: list[str]) -> bool:
    """Line by line; an expected line that is exactly `...` stands for any number of lines."""
    if not expected:
        return not actual
    if expected[0] == "...":
        return any(output_matches(expected[1:], actual[i:]) for i in range(len(actual) + 1))
    return (
        bool(actual)
        and line_matches(expected[0], actual[0])
        and output_matches(expected[1:], actual[1:])
    )


def normalise(output: str, workdir: Path) -> list[str]:
    """The documented normalisation: the run's folder reads `.`, trailing blanks and blank last lines go."""
    output = output.replace(str(workdir) + os.sep, "").replace(str(workdir), ".")
    lines = [line.rstrip() for line in output.splitlines()]
    while lines and not lines[-1]:
        lines.pop()
    return lines


def write_entry_points(bin_dir: Path) -> None:
    """Run this checkout's commands, whatever an installed copy of the package points at."""
    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    bin_dir.mkdir()
    for name, target in scripts.items():
        module, func = target.split(":")
        path = bin_dir / name
        path.write_text(
            f"#!{sys.executable}\nimport sys\nfrom {module} import {func}\nsys.exit({func}())\n"
        )
        path.chmod(path.stat().st_mode | stat.S_IXUSR)


def make_example_folder(where: Path) -> None:
    """The files the examples start from (described on docs/dataset.md)."""
    from gtd.coco import export_coco
    from tests.tiny_data import make_tiny_dataset

    make_tiny_dataset(where / "tiny")
    # broken: a copy of tiny with one problem of each kind validate reports
    broken = where / "broken"
    shutil.copytree(where / "tiny", broken)
    shutil.copy(broken / "labels" / "img000.json", broken / "labels" / "ghost.json")
    import cv2

    mask = cv2.imread(str(broken / "masks" / "img001.png"), cv2.IMREAD_UNCHANGED)
    mask[0, 0] |= 64
    cv2.imwrite(str(broken / "masks" / "img001.png"), mask)
    doc = json.loads((broken / "labels" / "img002.json").read_text())
    doc["imageWidth"] = 640
    (broken / "labels" / "img002.json").write_text(json.dumps(doc))
    with (broken / "splits" / "test.txt").open("a") as f:
        f.write("img999\n")
    # labelme: one good file and one whose label is not a grasp type, each beside its image
    labelme = where / "labelme"
    labelme.mkdir()
    for i, label in ((1, "pinch"), (2, "handle")):
        doc = json.loads((where / "tiny" / "labels" / "img000.json").read_text())
        doc["imagePath"] = f"mug_00{i}.png"
        doc["shapes"] = doc["shapes"][:1]
        doc["shapes"][0]["label"] = label
        (labelme / f"mug_00{i}.json").write_text(json.dumps(doc))
        shutil.copy(where / "tiny" / "images" / "img000.png", labelme / f"mug_00{i}.png")
    # bomb.coco.json: tiny's export with an RLE that claims 100000x100000 pixels
    export_coco(where / "tiny", where / "bomb.coco.json")
    coco = json.loads((where / "bomb.coco.json").read_text())
    coco["annotations"].append(
        {
            "id": 99,
            "image_id": 6,
            "category_id": 4,
            "iscrowd": 0,
            "segmentation": {"size": [100000, 100000], "counts": "0000"},
        }
    )
    (where / "bomb.coco.json").write_text(json.dumps(coco))
    (where / "adir").mkdir()


EXAMPLES = collect_examples()
# a block of many commands takes tens of seconds (a process start each): the suite's `slow` mark
PARAMS = [
    pytest.param(e, id=e.id, marks=[pytest.mark.slow] if len(e.steps) > 4 else []) for e in EXAMPLES
]


@pytest.fixture(scope="module")
def example_template(tmp_path_factory: pytest.TempPathFactory) -> Path:
    where = tmp_path_factory.mktemp("example_template")
    make_example_folder(where)
    return where


@pytest.mark.parametrize("example", PARAMS)
def test_console_example(example: Example, example_template: Path, tmp_path: Path) -> None:
    """Each block runs in a fresh copy of the example folder; its commands share it, in order."""
    work = tmp_path / "work"
    shutil.copytree(example_template, work)
    write_entry_points(tmp_path / "bin")
    env = {
        **os.environ,
        "PATH": f"{tmp_path / 'bin'}{os.pathsep}{os.environ['PATH']}",
        "PYTHONPATH": f"{ROOT}{os.pathsep}{os.environ.get('PYTHONPATH', '')}",
        "PYTHONUNBUFFERED": "1",
        "COLUMNS": "100",
        "OMP_NUM_THREADS": "1",
        "OMP_WAIT_POLICY": "PASSIVE",
        "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl"),
        "MPLBACKEND": "Agg",
        "TERM": "dumb",
    }
    for command, expected in example.steps:
        run = subprocess.run(
            ["bash", "-c", command],
            cwd=work,
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            timeout=300,
        )
        actual = normalise(run.stdout, work)
        want = list(expected)
        while want and not want[-1].strip():
            want.pop()
        assert output_matches(want, actual), (
            f"{example.id}: `$ {command}` printed\n"
            + "\n".join(actual)
            + "\n\nbut the page shows\n"
            + "\n".join(want)
        )


def test_example_rules() -> None:
    assert output_matches(["a ... c", "...", "z"], ["a b c", "x", "y", "z"])
    assert output_matches(["...", "z"], ["z"])
    assert not output_matches(["a"], ["a", "b"])
    assert not output_matches(["a ... c"], ["a b d"])
    assert parse_console("$ a \\\n  b\nout\n$ c\n") == [("a  b", ("out",)), ("c", ())]
    assert EXAMPLES, "no ```console examples found"


# ----------------------------------------------------------------------------------------------
# numbers on the results page

# a number: not part of a word or path ("ycb6", "v2", "a/3"), but both sides of "640x480"
NUMBER = re.compile(r"(?<![A-Za-wyz_.\-/\d])\d+(?:\.\d+)?(?![\d])")
LINK = re.compile(r"\]\(([^)\s]+)\)")
CODE_SPAN = re.compile(r"`[^`]*`")


def stored_text(targets: list[Path]) -> tuple[str, list[float]]:
    """The text of the linked outputs (a folder: every text file in it) and every number in it."""
    texts = []
    for target in targets:
        files = sorted(target.rglob("*")) if target.is_dir() else [target]
        for f in files:
            if f.is_file() and f.suffix in {".md", ".txt", ".json", ".csv", ".log", ".yaml"}:
                texts.append(f.read_text(encoding="utf-8", errors="replace"))
    text = "\n".join(texts)
    return text, [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?(?:[eE]-?\d+)?", text)]


def number_in(token: str, text: str, numbers: list[float]) -> bool:
    """Written the same way, or a stored number (or a stored fraction as a percentage) rounded to it."""
    if re.search(rf"(?<![\d.]){re.escape(token)}(?![\d])", text):
        return True
    decimals = len(token.split(".")[1]) if "." in token else 0
    value = float(token)
    return any(
        math.isclose(round(x * scale, decimals), value, abs_tol=1e-9)
        for x in numbers
        for scale in (1, 100)
    )


def link_targets(text: str, page: Path) -> list[Path]:
    out = []
    for target in LINK.findall(text):
        path = (page.parent / target.split("#")[0]).resolve()
        if RESULTS in path.parents:
            # a link to a stored file cites its run folder (a page cannot link to a folder)
            out.append(path.parent if path.is_file() and path.parent != RESULTS else path)
    return out


def results_claims(page: Path) -> list[tuple[str, str, list[Path]]]:
    """(number, its line, the stored outputs its table row, else its paragraph or table, else its section cites)."""
    text = re.sub(r"^```.*?^```", "", page.read_text(encoding="utf-8"), flags=re.S | re.M)
    claims = []
    for section in re.split(r"^#{2,} ", text, flags=re.M)[1:]:
        heading, _, body = section.partition("\n")
        section_links = link_targets(body, page)
        for block in re.split(r"\n\s*\n", body):
            block_links = link_targets(block, page) or section_links
            for line in block.splitlines():
                # a table row cites what it links to; a paragraph, what any of its lines links to
                row = line.lstrip().startswith("|")
                line_links = (link_targets(line, page) if row else []) or block_links
                prose = LINK.sub("]", CODE_SPAN.sub("", line))
                prose = re.sub(r"\[([^\]]*)\]", r"\1", prose)
                for token in NUMBER.findall(prose):
                    claims.append((token, f"{heading}: {line.strip()}", line_links))
    return claims


def test_results_numbers_have_sources() -> None:
    page = DOCS / "results.md"
    missing = []
    cache: dict[tuple[Path, ...], tuple[str, list[float]]] = {}
    for token, where, targets in results_claims(page):
        key = tuple(targets)
        if key not in cache:
            cache[key] = stored_text(targets)
        text, numbers = cache[key]
        if not targets or not number_in(token, text, numbers):
            missing.append(f"{token!r} in: {where[:160]}")
    assert not missing, "numbers on docs/results.md without a stored source:\n" + "\n".join(missing)


def test_number_matching() -> None:
    assert number_in("90.0", "| 90.0 % [80, 95] |", [])
    assert number_in("0.379", "", [0.37948])
    assert number_in("37.9", "", [0.37948])
    assert not number_in("0.38", "", [0.37])
    assert NUMBER.findall("ycb6 at 640x480: 1.6 / 20.4, 7.2x, [94, 100]") == [
        "640",
        "480",
        "1.6",
        "20.4",
        "7.2",
        "94",
        "100",
    ]


# ----------------------------------------------------------------------------------------------
# stored outputs, API reference, vocabulary


# how a command.txt or README.md names the code that ran: "code: git tag NAME" (or a commit)
CODE_VERSION = re.compile(r"\bgit tag\b|\bcode\b", re.I)


def test_stored_outputs_are_cited_and_described() -> None:
    """Every stored file is linked from a page (itself or a folder above it) and has provenance."""
    cited = "\n".join(p.read_text(encoding="utf-8") for p in doc_pages())
    problems = []
    for f in sorted(RESULTS.rglob("*")):
        if not f.is_file():
            continue
        rel = f.relative_to(DOCS)
        if f.name in ("command.txt", "README.md"):  # provenance of the outputs beside it
            continue
        # the file itself, or a run folder it lies in (results/AREA/RUN/...), not a whole area
        ancestors = [rel, *(a for a in rel.parents if len(a.parts) >= 3)]
        if (
            DOCS / rel.parts[0] / rel.parts[1] / "command.txt"
        ).is_file():  # an area that is one run
            ancestors.append(Path(rel.parts[0], rel.parts[1]))
        if not any(
            f"{a.as_posix()}/" in cited
            or f"{a.as_posix()})" in cited
            or f"{a.as_posix()}`" in cited
            for a in ancestors
        ):
            problems.append(f"{rel}: not cited by any page")
        described = [
            d / name
            for d in [f.parent, *f.parent.parents]
            if d == RESULTS or RESULTS in d.parents
            for name in ("command.txt", "README.md")
            if (d / name).is_file() and CODE_VERSION.search((d / name).read_text(encoding="utf-8"))
        ]
        if not described:
            problems.append(
                f"{rel}: no command.txt or README.md naming its command and code version"
            )
    assert not problems, "\n".join(problems)


def test_api_reference_covers_every_module() -> None:
    """Each package has an API page whose module list the build makes from the files on disk."""
    sys.path.insert(0, str(ROOT))
    try:
        from mkdocs_hooks import MARKER, public_modules
    finally:
        sys.path.remove(str(ROOT))
    reference = "\n".join(p.read_text() for p in (DOCS / "api").glob("*.md"))
    listed = set(MARKER.findall(reference))
    packages = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["mypy"]["packages"]
    assert listed == set(packages)
    assert "gtd.taxonomy" in public_modules("gtd")
    assert "sim_check.experiment" in public_modules("sim_check")
    assert not [m for m in public_modules("models") if "._" in m]


TRACKER = [
    (re.compile(r"\bround \d+\b|\bround-\d\b|\bround\d\b", re.I), "a tuning round"),
    (re.compile(r"\bissues? #?\d+\b|(?<![\w&])#\d+\b", re.I), "an issue number"),
    (
        re.compile(r"(?<![\w./-])(?=[0-9a-f]*[a-f])(?=[0-9a-f]*\d)[0-9a-f]{7,40}(?![\w-])"),
        "a commit hash",
    ),
]


def test_pages_carry_no_tracker_vocabulary() -> None:
    found = []
    for page in doc_pages():
        for n, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1):
            for pattern, what in TRACKER:
                if pattern.search(line):
                    found.append(f"{page.relative_to(ROOT)}:{n}: {what}: {line.strip()[:120]}")
    assert not found, "\n".join(found)


def test_readme_fits_one_screen() -> None:
    assert len((ROOT / "README.md").read_text().splitlines()) <= 70
