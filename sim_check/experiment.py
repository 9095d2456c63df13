"""`gtd-sim-check`: the paper's grasping experiment (Table 2), ours against the random-normal baseline.

For each object and trial: place the object at a random pose on the table, render the RGB-D frame
from the scene's camera, find the ROI with VOCUS2 saliency, get the grasp-type maps (a model
checkpoint, or with `--oracle-prior` the ground-truth masks from segmentation, which separates vision
errors from planning errors), compute Ω, plan from it, and run the baseline on the same scene with
the same attempt budget, kinematic pre-filter and counting rule (`sim_check.trial`). Writes to
`--out`:

- `results.csv`: one row per trial and method (`method` prior|baseline, `object`, `trial`,
  `success`, `success_strict`, `attempts`, `seconds`, and details); trials already there are
  skipped (resumable);
- `table2.md`: success rates (lift-and-hold and strict, with 95 % Wilson intervals) and mean
  attempts (over successful trials and over all trials) per object and method, the paper's
  Table 2 layout, with seconds per plan and what ranking changed;
- `summary.json`: the same numbers, per method and per object;
- `timing.json`: seconds per plan and per attempt;
- `snapshots/`: PNGs of the frame with Ω and the grasps found (the first `--snapshots` trials);
- `config.json`: the options that identify the experiment and the code that ran it
  (`code_digest`; a rerun with other options or other code is refused), and
  `config.yaml`: the resolved settings (`sim_check.spec.SimCheckConfig`; `--config FILE` reads
  such a file, `key=value` arguments override it, e.g. `attempt.lift=0.12`).

With `--shard I/N` a process runs every N-th trial (from the I-th, 0-based) and writes its rows to
`--out`/shards/I-of-N/results.csv, so N processes or machines can share one `--out` folder;
`--merge DIR` then writes results.csv, table2.md, summary.json and timing.json of the union, the
same bytes as one process running every trial. `--executor local|submitit|ray --shards N` does
both: it runs the N shards with that engine, then merges them.
"""

from __future__ import annotations

import argparse
import functools
import hashlib
import importlib.util
import json
import multiprocessing
import os
import sys
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

from gtd.command import add_shard_option, command, positive_int
from gtd.config import save_config
from gtd.io import atomic_write_text
from gtd.object_files import register_objects, registered_objects
from gtd.objects import ObjectSpec
from gtd.shard import (
    Shard,
    ShardRunner,
    add_executor_arguments,
    executor_options,
    run_shards,
    shard_argv,
)
from sim_check.grasp.attempt import AttemptConfig
from sim_check.grasp.ours import STALL
from sim_check.report import write_reports
from sim_check.results import Row, read_results, write_results
from sim_check.shards import (
    check_shard_config,
    complete_trials,
    merge_shards,
    read_config,
    shard_dir,
    shard_trials,
)
from sim_check.spec import (
    FALLBACKS,
    PUSH_K,
    ExperimentError,
    SimCheckConfig,
    TrialSpec,
    load_sim_config,
    object_names,
    object_set,
    placement,
)
from sim_check.vision.support import ROI_MASKS

CONFIG_FLAGS = {
    "hand": "hand",
    "objects": "objects",
    "trials": "trials",
    "seed": "seed",
    "clutter": "clutter",
    "target": "target",
    "placement": "placement",
    "occlusion": "occlusion",
    "max_attempts": "max_attempts",
    "n_feasible": "n_feasible",
    "switch_after": "switch_after",
    "fallback": "fallback",
    "roi_mask": "roi_mask",
    "push_k": "attempt.push_k",
    "width": "width",
    "height": "height",
    "snapshots": "snapshots",
    "failure_snapshots": "failure_snapshots",
}
"""Options that set a `SimCheckConfig` field (flag's dest -> the field's dotted key): given, they
override `--config`; `key=value` arguments override both."""


def build_parser() -> argparse.ArgumentParser:
    """Options of `gtd-sim-check`."""
    d = SimCheckConfig()
    p = argparse.ArgumentParser(
        prog="gtd-sim-check",
        description=(__doc__ or "").split("\n")[0],
        epilog="settings, each overriding the one before: --config FILE (YAML, the fields of "
        "config.yaml), then the options above, then key=value arguments (e.g. n_feasible=1 "
        "attempt.lift=0.12)",
    )
    p.add_argument("--config", help="YAML file of settings (as a results folder's config.yaml)")
    p.add_argument("overrides", nargs="*", metavar="key=value", help="setting overrides")
    p.add_argument(
        "--hand", choices=("shadow", "barrett", "gripper"), help=f"hand model (default {d.hand})"
    )
    p.add_argument(
        "--objects",
        help="ycb6 (default), household (the 12 household objects, unseen by the YCB tuning), "
        "train, tune, test (the object-level split), an object file FILE.yaml, or a "
        "comma-separated list of these and object names",
    )
    p.add_argument(
        "--clutter",
        type=int,
        metavar="K",
        help="K objects on the table: the target and K-1 others from the object set around it, "
        "not touching; only the target may be lifted (default 1: the target alone)",
    )
    p.add_argument(
        "--placement",
        choices=("centre", "table"),
        help="centre (default: the object within 6 cm of the table centre, one camera pose and "
        "light) or table (anywhere in the reachable table area with any yaw, the camera pose "
        "jittered and the light drawn per trial)",
    )
    p.add_argument(
        "--occlusion",
        action="store_true",
        default=None,
        help="in clutter, the tallest other object stands between the camera and the target, "
        "covering 20-50 %% of its pixels where it can (recorded per trial: column occluded)",
    )
    p.add_argument(
        "--target",
        choices=("saliency", "given", "none"),
        help="in clutter, what ours is told of the target: saliency (default: nothing, VOCUS2's "
        "ROI picks an object) or given (the target's box is Ω's ROI, as a detector's box); the "
        "baseline samples the target either way. none: neither is told, the baseline samples "
        "every visible object, and any one object lifted alone succeeds",
    )
    p.add_argument(
        "--failure-snapshots",
        type=int,
        choices=(0, 1, 2),
        help="PNGs of failed trials in snapshots/failures/ (the best attempt and why it failed, "
        "half size): 1 ours (default), 2 ours and the baseline, 0 none",
    )
    p.add_argument("--trials", type=int, help=f"trials per object (default {d.trials})")
    src = p.add_mutually_exclusive_group()
    src.add_argument(
        "--checkpoint",
        help="a gtd-train checkpoint or a gtd-export folder giving the grasp-type maps",
    )
    src.add_argument(
        "--oracle-prior", action="store_true", help="ground-truth masks instead of a model"
    )
    p.add_argument("--out", help="output folder (resumes what is there)")
    p.add_argument(
        "--workers",
        type=positive_int,
        default=1,
        help="worker processes (one trial each; default 1)",
    )
    p.add_argument(
        "--seed",
        type=int,
        help="experiment seed: 0-9 development (tuning allowed), 100 and up report seeds "
        f"(default {d.seed})",
    )
    p.add_argument(
        "--max-attempts",
        type=int,
        help=f"attempt budget of both methods (default {d.max_attempts})",
    )
    p.add_argument(
        "--n-feasible",
        type=int,
        help="both methods search on to this many held grasps (attempts counted), or to the "
        f"first that passes the strict test, and execute the best-ranked (default {d.n_feasible})",
    )
    p.add_argument(
        "--switch-after",
        type=int,
        metavar="N",
        help="ours gives s* and then each other grasp type the maps predict in the ROI (up to "
        f"two, by score) N attempts in turn; 0: s* alone, as the paper (default {d.switch_after})",
    )
    p.add_argument(
        "--fallback",
        choices=FALLBACKS,
        help=f"power: once a held grasp of ours fails the strict test, or {STALL} attempts held "
        "nothing, the search alternates power grasps around the same point and part with the "
        f"rest (default {d.fallback})",
    )
    p.add_argument(
        "--roi-mask",
        choices=ROI_MASKS,
        help="support: VOCUS2's ROI is looked for only on what depth shows standing on the "
        f"table; none: on the whole image, as the paper (default {d.roi_mask})",
    )
    p.add_argument(
        "--push-k", type=float, help=f"strict test force, times the weight (default {PUSH_K:g})"
    )
    p.add_argument("--snapshots", type=int, help="trials per object with PNG snapshots (default 1)")
    p.add_argument("--width", type=int, help=f"frame width (default {d.width})")
    p.add_argument("--height", type=int, help=f"frame height (default {d.height})")
    p.add_argument(
        "--vision-only",
        action="store_true",
        help="no physics: the model's s* and p against the oracle's on the same trial frames "
        "(writes vision.csv and vision.json; needs --checkpoint)",
    )
    add_shard_option(
        p,
        what="trials",
        note="into --out/shards/I-of-N; then --merge OUT (every N-th trial from the I-th, 0-based)",
    )
    p.add_argument(
        "--merge", metavar="DIR", help="write the reports of the union of DIR's shards and stop"
    )
    add_executor_arguments(p)
    return p


def resolve_config(args: argparse.Namespace) -> SimCheckConfig:
    """The settings: `--config` (or the defaults), the options given, then `key=value`s.

    Raises:
        gtd.errors.ConfigError, ExperimentError: bad files, keys or values.
    """
    given = [
        f"{key}={json.dumps(getattr(args, dest))}"
        for dest, key in CONFIG_FLAGS.items()
        if getattr(args, dest) is not None
    ]
    return load_sim_config(args.config, overrides=[*given, *args.overrides])


def run_vision(args: argparse.Namespace, cfg: SimCheckConfig) -> Row:
    """`--vision-only`: `sim_check.vision_check` on this experiment's trial frames."""
    from sim_check.vision_check import run_vision_only, summary_line

    if cfg.placement != "centre":
        raise ExperimentError("--vision-only runs the centre placement only")
    if not args.checkpoint:
        raise ExperimentError("--vision-only compares a model with the oracle: give --checkpoint")
    if not args.out:
        raise ExperimentError("--out is required")
    summary = run_vision_only(
        checkpoint=args.checkpoint,
        hand=cfg.hand,
        objects=object_names(cfg.objects),
        trials=cfg.trials,
        seed=cfg.seed,
        out=Path(args.out),
        placement=placement,
        width=cfg.width,
        height=cfg.height,
        object_set=functools.partial(object_set, cfg.objects),
        roi_mask=cfg.roi_mask,
    )
    print(summary_line(summary) + f"; {summary['seconds_per_frame']:.2f} s per frame")
    print(f"wrote {Path(args.out) / 'vision.csv'}")
    return summary


def _worker_init(objects: tuple[ObjectSpec, ...] = ()) -> None:
    register_objects(objects)  # objects from files: a spawned process has only the built-ins
    os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    try:
        import torch

        torch.set_num_threads(1)
    except ImportError:  # pragma: no cover
        pass


CODE_PACKAGES = ("gtd", "models", "sim_check")
"""The packages whose sources decide a trial's outcome (`code_digest`)."""


@functools.cache
def code_digest() -> str:
    """The first 16 hex digits of the sha256 of `CODE_PACKAGES`' Python sources (each file's path
    inside its package and its bytes): which code a folder's trials ran with, whatever the
    checkout (a `git worktree` of a tag gives the tag's digest)."""
    h = hashlib.sha256()
    for package in CODE_PACKAGES:
        spec = importlib.util.find_spec(package)
        if spec is None or spec.origin is None:  # pragma: no cover - the layout ships all three
            raise ExperimentError(f"package {package} not found")
        root = Path(spec.origin).parent
        for f in sorted(root.rglob("*.py")):
            h.update(f.relative_to(root.parent).as_posix().encode() + b"\0" + f.read_bytes())
    return h.hexdigest()[:16]


def experiment_config(cfg: SimCheckConfig, prior: str) -> dict[str, Any]:
    """What `config.json` records of an experiment, the keys a resumed run must match (then the
    objects and trials). Keys appear only where they differ from the settings of older folders
    (`clutter` above 1, `attempt` settings other than `push_k`), so those folders still resume."""
    config: dict[str, Any] = {
        "hand": cfg.hand,
        "prior": prior,
        "seed": cfg.seed,
        "max_attempts": cfg.max_attempts,
        "n_feasible": cfg.n_feasible,
        "push_k": float(cfg.attempt.push_k),
        "width": cfg.width,
        "height": cfg.height,
    }
    if cfg.clutter > 1:
        config["clutter"] = cfg.clutter
    if cfg.target != "saliency":
        config["target"] = cfg.target
    if cfg.placement != "centre":
        config["placement"] = cfg.placement
    if cfg.occlusion:
        config["occlusion"] = True
    if cfg.switch_after:
        config["switch_after"] = cfg.switch_after
    if cfg.fallback != "none":
        config["fallback"] = cfg.fallback
    if cfg.roi_mask != "none":
        config["roi_mask"] = cfg.roi_mask
    default = asdict(AttemptConfig())
    changed = {k: v for k, v in asdict(cfg.attempt).items() if k != "push_k" and v != default[k]}
    if changed:
        config["attempt"] = changed
    return config


def run_experiment(
    cfg: SimCheckConfig,
    *,
    out: Path,
    checkpoint: str | None,
    shard: Shard | None = None,
    workers: int = 1,
) -> Row:
    """Run (or resume) the experiment (or its `shard`) that `cfg` describes into `out`.

    Args:
        cfg: the settings (checked, `sim_check.spec.check_sim_config`).
        out: output folder.
        checkpoint: model checkpoint, or None for the oracle prior.
        shard: run only this shard's trials, into `out`/shards/I-of-N.
        workers: worker processes (one trial each).

    Returns:
        dict with `summary` (None for a shard), `trials_run`, `rows`, `results`.

    Raises:
        ExperimentError: `out` holds another experiment, or shards of other settings.
    """
    from tqdm import tqdm

    from sim_check.trial import load_model, trial_rows

    if workers < 1:
        raise ExperimentError("--workers must be >= 1")
    objects = object_names(cfg.objects)
    if checkpoint:
        load_model(str(checkpoint))  # checked once, here: a bad model fails before any trial
    prior = "oracle" if checkpoint is None else f"checkpoint {checkpoint}"
    config = experiment_config(cfg, prior)
    cfg_path = out / "config.json"
    old = read_config(cfg_path) if cfg_path.exists() else None
    if old is not None:
        diff = {k: (old.get(k), v) for k, v in config.items() if old.get(k) != v}
        diff.update(
            {
                k: (old[k], None)
                for k in (
                    "clutter",
                    "target",
                    "placement",
                    "occlusion",
                    "attempt",
                    "switch_after",
                    "fallback",
                    "roi_mask",
                )
                if k in old and k not in config
            }
        )
        if diff:
            raise ExperimentError(
                f"{out} holds results of another experiment (differs in {diff}); use a new --out"
            )
    results = (out if shard is None else shard_dir(out, shard)) / "results.csv"
    rows: list[Row] = list(read_results(results))
    done = complete_trials(rows)
    ran_with = None if old is None else old.get("code")
    if done and ran_with not in (None, code_digest()):  # folders before the key still resume
        raise ExperimentError(
            f"{out} holds trials of other code (sources {ran_with}, now {code_digest()}): one "
            "table from two versions of the planner is no result; use a new --out"
        )
    config = {**config, "code": code_digest(), "objects": list(objects), "trials": cfg.trials}
    if shard is not None:
        check_shard_config(out, shard, config)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(cfg_path, json.dumps(config, indent=2) + "\n")
    save_config(out / "config.yaml", cfg)
    results.parent.mkdir(parents=True, exist_ok=True)
    if shard is not None:
        atomic_write_text(results.parent / "config.json", json.dumps(config, indent=2) + "\n")
    rows = [r for r in rows if (r["object"], int(r["trial"])) in done]
    snap = out / "snapshots"
    specs = [
        TrialSpec(
            hand=cfg.hand,
            object=obj,
            trial=t,
            seed=cfg.seed,
            oracle=checkpoint is None,
            checkpoint=checkpoint,
            budget=cfg.budget,
            snapshot_dir=str(snap) if t < cfg.snapshots else None,
            width=cfg.width,
            height=cfg.height,
            attempt=cfg.attempt,
            clutter=cfg.clutter,
            pool=objects,
            failure_dir=str(snap / "failures") if cfg.failure_snapshots else None,
            failure_methods=("prior", "baseline")[: cfg.failure_snapshots],
            target=cfg.target,
            placement=cfg.placement,
            occlusion=cfg.occlusion,
            switch_after=cfg.switch_after,
            fallback=None if cfg.fallback == "none" else cfg.fallback,
            roi_mask=cfg.roi_mask,
        )
        for obj, t in shard_trials(objects, cfg.trials, shard)
        if (obj, t) not in done
    ]
    if specs and cfg.snapshots > 0:
        snap.mkdir(exist_ok=True)
    if specs and cfg.failure_snapshots:
        (snap / "failures").mkdir(parents=True, exist_ok=True)

    def finish(new_rows: list[Row]) -> None:
        rows.extend(new_rows)
        write_results(results, rows)

    if not results.exists():
        write_results(results, rows)
    label = cfg.hand if shard is None else f"{cfg.hand} shard {shard}"
    bar = tqdm(total=len(specs), desc=f"{label} trials", unit="trial", disable=None)
    if workers == 1 or len(specs) <= 1:
        for s in specs:
            finish(trial_rows(s))
            bar.update()
    else:
        ctx = multiprocessing.get_context("spawn")
        with ctx.Pool(
            min(workers, len(specs)), initializer=_worker_init, initargs=(registered_objects(),)
        ) as pool:
            for new in pool.imap_unordered(trial_rows, specs):
                finish(new)
                bar.update()
    bar.close()
    summary = write_reports(out, config) if shard is None else None
    return {"summary": summary, "trials_run": len(specs), "rows": len(rows), "results": results}


def _check_run(args: argparse.Namespace) -> None:
    if args.vision_only:
        raise ExperimentError("--vision-only runs in one process: drop --executor/--shards")
    if not args.checkpoint and not args.oracle_prior:
        raise ExperimentError("one of --checkpoint or --oracle-prior is required")
    if not args.out:
        raise ExperimentError("--out is required")


def run_sharded(args: argparse.Namespace, argv: Sequence[str]) -> Row:
    """`--executor E --shards N`: the N shards run by engine E (each resumes what it wrote),
    then merged into `--out`.

    Raises:
        ExperimentError: a shard failed (its own error is printed by it).
    """
    if not args.shard.whole or args.merge:
        raise ExperimentError("--executor/--shards run and merge the shards: drop --shard/--merge")
    cfg = resolve_config(args)  # bad settings fail here, before any shard starts
    _check_run(args)
    object_names(cfg.objects)
    count = args.shards or 1
    runner = ShardRunner(main, tuple(shard_argv(argv)))
    codes = run_shards(
        runner,
        count,
        executor=args.executor or "local",
        folder=Path(args.out),
        options=executor_options(args.executor_option),
    )
    failed = [f"{i}/{count}" for i, c in enumerate(codes) if c != 0]
    if failed:
        raise ExperimentError(f"{args.out}: shards {failed} failed; rerun the command to resume")
    return merge_shards(Path(args.out))


@command(interrupted="interrupted; re-run the same command to continue")
def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of `gtd-sim-check`; returns the exit status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    args = build_parser().parse_args(argv)
    if args.executor or args.shards:
        result = run_sharded(args, argv)
    elif args.merge:
        result = merge_shards(Path(args.merge))
    else:
        cfg = resolve_config(args)
        if args.vision_only:
            run_vision(args, cfg)
            return 0
        _check_run(args)
        result = run_experiment(
            cfg,
            out=Path(args.out),
            checkpoint=args.checkpoint,
            shard=None if args.shard.whole else args.shard,
            workers=args.workers,
        )
    out = Path(args.merge or args.out)
    if result["summary"] is None:
        print(f"{result['trials_run']} trials run, results in {result['results']}")
        print(f"when every shard is done: gtd-sim-check --merge {out}")
        return 0
    print((out / "table2.md").read_text(), end="")
    if "shards" in result:
        print(f"merged {result['shards']} shards, results in {out / 'results.csv'}")
    else:
        print(f"{result['trials_run']} trials run, results in {out / 'results.csv'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
