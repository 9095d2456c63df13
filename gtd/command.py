"""The command layer: one runner for every `main(argv) -> int` and the options commands share.

`@command` wraps a command's `main` so that errors map to exit codes in one place:

    returned int          the command's own status (0 done, 1 problems found)
    GtdError              `error: FILE: reason` on stderr, its `exit_code` (2; CheckFailed 1)
    OSError               `error: FILE: reason` on stderr, 2 (a user's path that cannot be read or written)
    argparse usage error  argparse's usage and message, 2 (returned, not raised)
    KeyboardInterrupt     `interrupted` (or the command's resume hint), 130
    anything else         a bug: re-raised, so Python prints the traceback and exits 1

Plain `ValueError`s are not bad input: a library function that rejects a user's value raises a
`GtdError` (a `ValueError` subclass, so its callers' `except ValueError` still work) or is
wrapped by the command into one that names the file or option.

Shared options, each parsed once: `--device` (`add_device_option`, `resolve_device`), the
network input `--size` (`add_network_size_option`: WIDTHxHEIGHT, `trained` or `native`),
`--shard I/N` (`add_shard_option`), `--threshold` (`threshold_type`), `--no-progress`
(`add_progress_option`) and `--max-pixels` (`add_max_pixels_option`, applied by `@command` for
the call's duration).
"""

from __future__ import annotations

import argparse
import functools
import math
import sys
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Literal, Protocol, TypeAlias, overload

from gtd.errors import EXIT_INTERRUPTED, ConfigError, GtdError, report_error
from gtd.io import BYTES_PER_PIXEL, DEFAULT_MAX_PIXELS, set_max_pixels
from gtd.shard import Shard, parse_shard
from gtd.sizes import parse_size

if TYPE_CHECKING:
    import torch


class Main(Protocol):
    """A command's entry point: `main(argv=None) -> exit status` (argv None: `sys.argv[1:]`)."""

    def __call__(self, argv: Sequence[str] | None = None, /) -> int: ...


DEFAULT_DEVICE = "auto"
"""Every command's `--device` default: the (local rank's) GPU when CUDA is available, else the CPU."""

NetworkSize: TypeAlias = Literal["trained", "native"] | tuple[int, int]
"""A network input size: "trained" (the size the model was trained at, else the frame's own),
"native" (each frame's own size) or (h, w)."""

SIZE_KEYWORDS = ("trained", "native")
_DEPRECATED_SIZE = {"checkpoint": "trained"}  # gtd-eval's former word for the model's own size


@overload
def command(main: Main, *, interrupted: str = ...) -> Main: ...
@overload
def command(main: None = None, *, interrupted: str = ...) -> Callable[[Main], Main]: ...
def command(
    main: Main | None = None, *, interrupted: str = "interrupted"
) -> Main | Callable[[Main], Main]:
    """Decorate a command's `main(argv) -> int` with the toolkit's error-to-exit-code rule.

    Use as `@command` or `@command(interrupted="interrupted; re-run to continue")`. See the module
    docstring for the mapping. `--max-pixels` (if the parser has it) is the command's to set:
    `@command` resets the limit when `main` returns, so repeated calls in one process are
    independent.
    """

    def wrap(fn: Main) -> Main:
        @functools.wraps(fn)
        def run(argv: Sequence[str] | None = None) -> int:
            try:
                return int(fn(argv))
            except SystemExit as e:  # argparse's usage errors and --help
                if isinstance(e.code, int) or e.code is None:
                    return int(e.code or 0)
                print(e.code, file=sys.stderr)
                return 1
            except KeyboardInterrupt:
                print(interrupted, file=sys.stderr)
                return EXIT_INTERRUPTED
            except (GtdError, OSError) as e:
                return report_error(e)
            finally:
                set_max_pixels(None)

        return run

    return wrap(main) if main is not None else wrap


# ---------------------------------------------------------------------------------------------
# --device


def add_device_option(parser: argparse.ArgumentParser, *, what: str = "the network") -> None:
    """`--device auto|cpu|cuda|cuda:N` (default `DEFAULT_DEVICE`); resolve it with `resolve_device`."""
    parser.add_argument(
        "--device",
        default=DEFAULT_DEVICE,
        metavar="DEVICE",
        help=f"where {what} runs: auto (CUDA if available, else the CPU; default), cpu, cuda, "
        "cuda:N",
    )


def resolve_device(spec: str | None, *, local_rank: int = 0) -> torch.device:
    """A `--device` value as a `torch.device`; "auto" (or None) is GPU `local_rank` if CUDA is
    available, else the CPU.

    Raises:
        ConfigError: not a device torch knows, or CUDA asked for where there is none.
    """
    import torch

    spec = DEFAULT_DEVICE if spec is None else str(spec)
    if spec == "auto":
        if torch.cuda.is_available():
            return torch.device("cuda", local_rank)
        return torch.device("cpu")
    try:
        device = torch.device(spec)
    except (RuntimeError, TypeError, ValueError) as e:
        raise ConfigError(f"--device {spec!r}: {' '.join(str(e).split())}") from None
    if device.type == "cuda" and not torch.cuda.is_available():
        raise ConfigError(f"--device {spec}: CUDA is not available on this machine")
    if device.type not in ("cpu", "cuda", "mps"):
        raise ConfigError(f"--device {spec}: use auto, cpu, cuda or cuda:N")
    return device


# ---------------------------------------------------------------------------------------------
# --size (network input)


def parse_network_size(text: str) -> NetworkSize:
    """ "trained", "native" or WIDTHxHEIGHT -> a `NetworkSize` ((h, w) for WxH).

    "checkpoint" (gtd-eval's former keyword) is read as "trained" with a note on stderr.

    Raises:
        ConfigError: anything else.
    """
    word = text.strip().lower()
    if word in _DEPRECATED_SIZE:
        new = _DEPRECATED_SIZE[word]
        print(f"note: --size {word} is deprecated; it means --size {new}", file=sys.stderr)
        word = new
    if word in SIZE_KEYWORDS:
        return "trained" if word == "trained" else "native"
    try:
        return parse_size(text)
    except GtdError:
        raise ConfigError(
            f"--size must be 'trained', 'native' or WIDTHxHEIGHT such as 320x240, got {text!r}"
        ) from None


def _network_size_arg(text: str) -> NetworkSize:
    try:
        return parse_network_size(text)
    except ConfigError as e:
        raise argparse.ArgumentTypeError(e.reason) from None


_network_size_arg.__name__ = "size"


def add_network_size_option(parser: argparse.ArgumentParser) -> None:
    """`--size trained|native|WIDTHxHEIGHT` (default trained): the network's input size."""
    parser.add_argument(
        "--size",
        type=_network_size_arg,
        default="trained",
        metavar="WxH",
        help="network input size: 'trained' (the size the model was trained at, else each "
        "image's own; default), 'native' (each image's own size) or WIDTHxHEIGHT such as 320x240",
    )


# ---------------------------------------------------------------------------------------------
# --shard, --threshold, --max-pixels


def add_shard_option(
    parser: argparse.ArgumentParser, *, what: str = "work items", note: str = ""
) -> None:
    """`--shard I/N` (default 0/1, the whole job) parsed by `gtd.shard.parse_shard`."""
    parser.add_argument(
        "--shard",
        type=parse_shard,
        default=Shard(),
        metavar="I/N",
        help=f"run only the {what} whose index is I modulo N (N processes or machines, one "
        "--out; default 0/1: all)" + (f"; {note}" if note else ""),
    )


def parse_threshold(text: str | float, *, option: str = "--threshold") -> float:
    """A probability threshold in (0, 1); a pixel is positive where `prob > threshold`.

    Raises:
        ConfigError: not a number, not finite, or outside (0, 1).
    """
    try:
        value = float(text)
    except (TypeError, ValueError):
        raise ConfigError(f"{option} must be a number in (0, 1), got {text!r}") from None
    if not (math.isfinite(value) and 0.0 < value < 1.0):
        raise ConfigError(f"{option} must be in (0, 1), got {text!r}")
    return value


def threshold_type(text: str) -> float:
    """argparse `type=` for `--threshold` (see `parse_threshold`)."""
    try:
        return parse_threshold(text)
    except ConfigError as e:
        raise argparse.ArgumentTypeError(e.reason) from None


threshold_type.__name__ = "threshold"


def _int_at_least(low: int, name: str, doc: str) -> Callable[[str], int]:
    """An argparse `type=` for integers >= `low`; `name` is what argparse calls it in errors."""

    def parse(text: str) -> int:
        try:
            value: int | None = int(text)
        except ValueError:
            value = None
        if value is None or value < low:
            raise argparse.ArgumentTypeError(f"must be an integer >= {low}, got {text!r}")
        return value

    parse.__name__, parse.__doc__ = name, doc
    return parse


positive_int = _int_at_least(
    1,
    "count",
    "argparse `type=` for counts that must be >= 1 (`--workers`, `--n`, `--max-pixels`).",
)
non_negative_int = _int_at_least(
    0, "integer", "argparse `type=` for integers that must be >= 0 (seeds, `--workers 0`)."
)


def add_max_pixels_option(parser: argparse.ArgumentParser) -> None:
    """`--max-pixels N`: the largest image, mask or array area read; apply with `apply_limits`."""
    parser.add_argument(
        "--max-pixels",
        type=positive_int,
        default=None,
        metavar="N",
        help=f"refuse images, masks, arrays and declared sizes larger than N pixels, before "
        f"allocating them (default {DEFAULT_MAX_PIXELS}, or GTD_MAX_PIXELS); files read whole "
        f"may hold {BYTES_PER_PIXEL} bytes per pixel",
    )


def add_progress_option(parser: argparse.ArgumentParser, *aliases: str) -> None:
    """`--no-progress` (args.no_progress): no progress bars; `aliases` are older names of it."""
    parser.add_argument(
        "--no-progress",
        *aliases,
        dest="no_progress",
        action="store_true",
        help="no progress bars (they are shown on a terminal only)",
    )


def apply_limits(args: argparse.Namespace) -> None:
    """Set this process's pixel limit from `--max-pixels` (reset by `@command` on return)."""
    value = getattr(args, "max_pixels", None)
    if value is not None:
        set_max_pixels(int(value))


__all__ = [
    "DEFAULT_DEVICE",
    "SIZE_KEYWORDS",
    "NetworkSize",
    "add_device_option",
    "add_max_pixels_option",
    "add_network_size_option",
    "add_progress_option",
    "add_shard_option",
    "apply_limits",
    "command",
    "non_negative_int",
    "parse_network_size",
    "parse_threshold",
    "positive_int",
    "resolve_device",
    "threshold_type",
]
