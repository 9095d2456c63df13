"""MkDocs hook: the API reference lists every public module of a package, found on disk.

A page under docs/api/ holds a line `<!-- modules: PACKAGE -->`; at build time it becomes the
package's own docstring (`::: PACKAGE` without members) and one `::: MODULE` per public module
below it, so a module added, moved or removed needs no edit of the docs.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent
MARKER = re.compile(r"^<!-- modules: ([\w.]+) -->$", re.M)


def public_modules(package: str) -> list[str]:
    """The package and its modules, in path order; modules or folders named `_x` are private."""
    base = ROOT.joinpath(*package.split("."))
    names = [package]
    for f in sorted(base.rglob("*.py")):
        parts = f.relative_to(ROOT).with_suffix("").parts
        if any(p.startswith("_") and p != "__init__" for p in parts) or "__pycache__" in parts:
            continue
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        if name not in names:
            names.append(name)
    return names


def api_markdown(package: str) -> str:
    blocks = []
    for name in public_modules(package):
        options = (
            "\n    options:\n      members: false"
            if (ROOT / Path(*name.split(".")) / "__init__.py").is_file()
            else ""
        )
        blocks.append(f"::: {name}{options}\n")
    return "\n".join(blocks)


def on_page_markdown(markdown: str, **kwargs: Any) -> str:
    return MARKER.sub(lambda m: api_markdown(m.group(1)), markdown)
