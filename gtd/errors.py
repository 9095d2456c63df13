"""The toolkit's error hierarchy and the one rule every command's `main` uses to report errors.

Every error a user can cause is a `GtdError` (a `ValueError`) that names the file it is about::

    GtdError                 bad input or usage                          -> exit 2
    ├── DatasetError         a file or folder breaks the gtd-v1 format
    │   ├── LabelmeError     a labelme JSON breaks the schema
    │   └── LimitError       a declared or decoded size exceeds the limit
    ├── ConfigError          a config file or option is wrong
    └── CheckFailed          the command ran and a check it makes failed  -> exit 1

The other packages subclass these where a caller needs to tell errors apart:
`models.CheckpointError`, `WeightsError`, `PredictorError`, `eval.cli.EvalError`,
`sim_check`'s `AnalyzeError`, `ExperimentError`, `HandError` and `gtd.offscreen.RenderError`
are GtdErrors (exit 2); `models.export.ExportError` (a failed parity check) and
`train.train.TrainingError` (a non-finite loss) are CheckFailed (exit 1). Exit codes of every command: 0 done, 1 problems found or a check failed, 2 bad input or
usage; errors print one `error: FILE: reason` line and never a traceback.
"""

from __future__ import annotations

import os
import reprlib
import sys
from typing import Any, ClassVar

EXIT_OK = 0
EXIT_PROBLEMS = 1
EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130


class GtdError(ValueError):
    """Bad input: `GtdError(path, reason)` or `GtdError(reason)`; the message starts with the path.

    Attributes:
        path: the file or folder the error is about, or None.
        reason: what is wrong with it.
        exit_code: the command's exit status for this error (2: bad input).
    """

    exit_code: ClassVar[int] = EXIT_BAD_INPUT

    def __init__(self, *args: Any) -> None:
        if len(args) == 2:
            path, reason = args
            self.path: str | None = None if path is None else os.fspath(path)
        elif len(args) == 1:
            self.path, reason = None, args[0]
        else:
            raise TypeError(f"{type(self).__name__} takes (reason) or (path, reason)")
        self.reason = str(reason)
        super().__init__(f"{self.path}: {self.reason}" if self.path is not None else self.reason)

    def __reduce__(self) -> tuple[Any, ...]:  # picklable across worker processes
        return (type(self), (self.path, self.reason))


class DatasetError(GtdError):
    """A file or folder does not hold what the `gtd-v1` format or a command expects."""

    path: str  # always names the file or folder

    def __init__(self, path: str | os.PathLike[str], reason: str) -> None:
        super().__init__(path, reason)


class LabelmeError(DatasetError):
    """A labelme JSON file breaks the schema; the message names the file and the shape."""


class LimitError(DatasetError):
    """A declared or decoded size (image, mask, RLE, embedded data) is above the allowed limit.

    Refused before anything of that size is allocated; raise the limit with `--max-pixels`.
    """


class ConfigError(GtdError):
    """A config file, key or option value is wrong."""


class CheckFailed(GtdError):
    """The command ran, and a check it makes failed (exit 1, not 2)."""

    exit_code: ClassVar[int] = EXIT_PROBLEMS


_SHOWN = reprlib.Repr()  # keyword arguments need Python 3.12
_SHOWN.maxlevel, _SHOWN.maxstring, _SHOWN.maxother = 3, 60, 60
_SHOWN.maxlist = _SHOWN.maxtuple = _SHOWN.maxdict = _SHOWN.maxset = 6
_SHOWN.maxlong = 40


def shown(value: Any) -> str:
    """A short repr of a value from a file, for error messages (bounded for any input size)."""
    return _SHOWN.repr(value)


def error_line(exc: BaseException) -> str:
    """The one-line `error: FILE: reason` text for an error (no traceback)."""
    if isinstance(exc, OSError) and not isinstance(exc, GtdError):
        name = exc.filename2 if exc.filename2 is not None else exc.filename
        reason = exc.strerror or str(exc) or type(exc).__name__
        if isinstance(exc, FileExistsError) and exc.filename2 is None and os.path.isfile(name):
            reason = "exists and is a file, not a folder"  # mkdir of an --out that is a file
        return f"error: {os.fsdecode(name)}: {reason}" if name is not None else f"error: {reason}"
    text = str(exc).strip() or type(exc).__name__
    return "error: " + " ".join(text.splitlines())


def report_error(exc: BaseException) -> int:
    """Print `error: FILE: reason` for `exc` to stderr and return the command's exit status.

    `GtdError`s carry their own status; `OSError`s and other `ValueError`s are bad input (2);
    `KeyboardInterrupt` is 130. Every command's `main` ends in
    `except (GtdError, OSError) as e: return report_error(e)` (or catches `ValueError`, which
    `GtdError` is, where plain ValueErrors mean bad input too).
    """
    if isinstance(exc, KeyboardInterrupt):
        print("interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    print(error_line(exc), file=sys.stderr)
    return exc.exit_code if isinstance(exc, GtdError) else EXIT_BAD_INPUT


__all__ = [
    "EXIT_BAD_INPUT",
    "EXIT_INTERRUPTED",
    "EXIT_OK",
    "EXIT_PROBLEMS",
    "CheckFailed",
    "ConfigError",
    "DatasetError",
    "GtdError",
    "LabelmeError",
    "LimitError",
    "error_line",
    "report_error",
    "shown",
]
