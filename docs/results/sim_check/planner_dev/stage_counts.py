"""Ours' counts in development runs, for the stages' summary scripts: trials held / strict /
DexGraspBench, mean attempts, and the trials whose outcome changed between two runs.

usage: from a stage's folder, `sys.path.insert(0, "..")` then `import stage_counts`.
"""

import csv
from pathlib import Path

COLUMNS = ("success", "success_strict", "success_dgb", "attempts")


def rows(folder: Path | str, method: str = "prior") -> list[dict[str, str]]:
    """The rows of one method (ours: "prior") in a run's results.csv."""
    with open(Path(folder) / "results.csv", newline="") as f:
        return [r for r in csv.DictReader(f) if r["method"] == method]


def counts(trials: list[dict[str, str]]) -> str:
    """ "held / strict / DexGraspBench / mean attempts" of `trials`."""
    held, strict, dgb = (sum(int(r[c]) for r in trials) for c in COLUMNS[:3])
    return (
        f"{held} / {strict} / {dgb} / {sum(int(r['attempts']) for r in trials) / len(trials):.2f}"
    )


def changed(run: str, before: Path | str, after: Path | str) -> list[str]:
    """One line per trial of ours whose held, strict, DexGraspBench or attempts differ."""
    old = {(r["object"], r["trial"]): r for r in rows(before)}
    lines = []
    for r in rows(after):
        key = (r["object"], r["trial"])
        a, b = (tuple(x[c] for c in COLUMNS) for x in (old[key], r))
        if a != b:
            lines.append(f"- {run} {key[0]} trial {key[1]}: {', '.join(a)} -> {', '.join(b)}")
    return lines


DEV_RUNS = ("dev_s1", "dev_s2", "dev_pybullet_s5")
DEV_COLUMNS = "| code | tune, seed 1 (18) | tune, seed 2 (18) | 43 meshes, seed 5 (86) | all 122 |"
FRESH_SEEDS = ("s3", "s4", "pybullet_s6")
"""The fresh development trials (dev_runs.sh with SEEDS="3 4" MESH_SEED=6), for `print_both`."""
FRESH_COLUMNS = (
    "| code | tune, seed 3 (18) | tune, seed 4 (18) | 43 meshes, seed 6 (86) | all 122 |"
)


def print_comparison(
    before: Path,
    labels: tuple[str, str],
    runs: tuple[str, ...] = DEV_RUNS,
    *,
    before_runs: tuple[str, ...] | None = None,
    prior: str = "oracle",
    header: str = DEV_COLUMNS,
    hand: str = "Shadow hand",
) -> None:
    """The 122 development trials of ours before (`before`/RUN, or `before`/`before_runs`) and
    after (./RUN): the counts per run and summed, then every trial whose outcome changed (a
    stage's summary.md)."""
    olds = [before / run for run in (before_runs or runs)]
    print(f"Ours, {hand}, {prior}: held / strict / DexGraspBench (counts) and mean attempts\n")
    print(header)
    print("|" + "---|" * (header.count("|") - 1))
    for label, folders in zip(labels, (olds, [Path(run) for run in runs]), strict=True):
        got = [rows(folder) for folder in folders]
        cells = [counts(r) for r in [*got, [t for r in got for t in r]]]
        print(f"| {label} | " + " | ".join(cells) + " |")
    print(
        "\nTrials whose outcome changed (held, strict, DexGraspBench, attempts: before -> after):\n"
    )
    for run, old in zip(runs, olds, strict=True):
        for line in changed(run, old, run):
            print(line)


def print_both(
    before: Path,
    labels: tuple[str, str],
    *,
    seeds: tuple[str, ...] = ("s1", "s2", "pybullet_s5"),
    before_prefix: str = "",
    header: str = DEV_COLUMNS,
) -> None:
    """`print_comparison` with the oracle prior (./dev_SEED), then with the `sim` model
    (./model_SEED), each against `before`/NAME_`before_prefix`SEED."""
    for prior, name in (("oracle", "dev"), ("the `sim` model", "model")):
        if name == "model":
            print("\n## With the `sim` model\n")
        runs = tuple(f"{name}_{seed}" for seed in seeds)
        olds = tuple(f"{name}_{before_prefix}{seed}" for seed in seeds)
        print_comparison(before, labels, runs, before_runs=olds, prior=prior, header=header)


def print_scans(labels: tuple[str, str], before: Path | str, after: Path | str) -> None:
    """The five scans' runs (Shadow, oracle, 2 trials each, seed 5) before and after: ours' and
    the baseline's counts, then every trial of ours whose outcome changed."""
    print("\n## The five scans, oracle, 2 trials each (seed 5)\n")
    print("| code | ours | baseline |\n|---|---|---|")
    for label, run in zip(labels, (before, after), strict=True):
        print(f"| {label} | {counts(rows(run))} | {counts(rows(run, 'baseline'))} |")
    print("\nTrials whose outcome changed:\n")
    for line in changed("scans", before, after):
        print(line)


LOW_COLUMNS = "| code | low parts, seed 1 (20) | low parts, seed 2 (20) | all 40 |"


def print_low_parts(
    before: Path, labels: tuple[str, str], *, before_runs: tuple[str, str] = ("low_s1", "low_s2")
) -> None:
    """`print_comparison` on the 40 trials of `low_parts`' generated parts (Shadow, oracle, seeds
    1 and 2): ./low_s1, ./low_s2 against `before`/`before_runs`."""
    print_comparison(
        before, labels, ("low_s1", "low_s2"), before_runs=before_runs, header=LOW_COLUMNS
    )


def print_stage(before: Path, labels: tuple[str, str], *, jaws: Path | None = None) -> None:
    """A stage's summary.md (`stage_runs.sh`'s runs): the Shadow hand's 122 development trials
    with either prior and the 40 low-part trials against `before`'s, then, with `jaws`, the jaw
    hands' tune trials of seed 1 (./gripper_s1, ./barrett_s1) against `jaws`'."""
    print("## Shadow hand\n")
    print_both(before, labels)
    print("\n## The generated low parts, oracle\n")
    print_low_parts(before, labels)
    for hand, title in (("gripper", "parallel gripper"), ("barrett", "Barrett-like hand")):
        if jaws is None:
            break
        print(f"\n## {title}, tune objects, seed 1\n")
        print_comparison(
            jaws,
            labels,
            (f"{hand}_s1",),
            header="| code | tune, seed 1 (18) | all 18 |",
            hand=title,
        )
