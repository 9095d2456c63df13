"""Build the real-photo GTD dataset: photos inside installed packages, our hand polygons, saved
through gtd-annotate's HTTP API.

    python bench/real_photo_set.py --out data/real_photos [--photos ID,ID...] [--index INDEX.yaml]

The index (`bench/real_photo_set/index.yaml`) lists each photo: where its package installed it
(read there, never copied into the repository), the command that installs it, its licence, its
split, and its labels: `labels/ID.json` beside the index (labelme JSON whose labels are grasp
types), or a package's own labelme JSON read in place with a `label_map` from object labels to
grasp types; and `preferred`, each part's first-choice grasp type for the real-photo check
(`bench/real_photos.py`). The builder:

1. writes each photo as OUT/images/ID.png (RGB; grey photos are converted), and `dataset.yaml`;
2. starts the annotation server (`annotate.server.make_server`) over OUT on a free port and
   PUTs each label document to `/api/labels/ID`, as the page does: the server validates it and
   writes `labels/ID.json` and the bit-packed `masks/ID.png`;
3. writes `splits/{train,val,test}.txt` from the index (a split by photo);
4. runs `gtd.dataset.validate_dataset` and prints its result.

A photo whose package is missing is left out with one line naming the install command
(`apt-get install -y opencv-doc`); with none left, or with a problem found, the exit status is 1
(2 for a bad index or label file). Rerunning overwrites the same files (every write is atomic).
"""

from __future__ import annotations

import argparse
import http.client
import importlib.util
import json
import sys
import threading
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from annotate.server import make_server
from gtd.command import command
from gtd.config import read_yaml
from gtd.dataset import DatasetInfo, create_dataset, validate_dataset, write_splits
from gtd.errors import ConfigError
from gtd.io import load_json, read_image, write_png
from gtd.label_map import parse_label_map
from gtd.labelme import parse_labelme, to_dict
from gtd.taxonomy import GRASP_TYPES

DEFAULT_INDEX = Path(__file__).with_name("real_photo_set") / "index.yaml"
SPLITS = ("train", "val", "test")


@dataclass(frozen=True)
class Photo:
    """One photo of the index: where it lies (None when its package is missing) and its labels."""

    id: str
    path: Path | None
    where: str  # the path looked for, for the message when it is missing
    install: str
    licence: str
    split: str
    entry: dict[str, Any]


@dataclass(frozen=True)
class Part:
    """One labelled part of a label document: the shapes that share a group_id (a shape without
    one is a part of its own)."""

    key: str  # "group G" or "shape K"
    description: str
    grasp_types: frozenset[str]
    shapes: tuple[int, ...]  # indices into the document's shapes, in order


def parts(doc: dict[str, Any]) -> list[Part]:
    """The parts of a labelme document (dict, grasp-type labels), in order of first shape."""
    groups: dict[str, list[int]] = {}
    for k, s in enumerate(doc["shapes"]):
        g = s.get("group_id")
        groups.setdefault(f"shape {k}" if g is None else f"group {g}", []).append(k)
    return [
        Part(
            key=key,
            description=next((str(doc["shapes"][k].get("description") or "") for k in ks), ""),
            grasp_types=frozenset(str(doc["shapes"][k]["label"]) for k in ks),
            shapes=tuple(ks),
        )
        for key, ks in groups.items()
    ]


def locate(entry: dict[str, Any]) -> tuple[Path | None, str]:
    """(path or None, the path looked for) of an entry's photo: `file` inside the Python package
    `python`, or `file` as an absolute path (a Debian package's)."""
    file = str(entry["file"])
    if "python" in entry:
        spec = importlib.util.find_spec(str(entry["python"]))
        if spec is None or spec.origin is None:
            return None, f"{entry['python']}/{file}"
        path = Path(spec.origin).parent / file
    else:
        path = Path(file)
    return (path if path.is_file() else None), str(path)


def read_index(path: str | Path) -> tuple[dict[str, Any], list[Photo]]:
    """The index and its photos, in index order.

    Raises:
        ConfigError: a photo without `id`, `file`, `install`, `licence` or a valid `split`, an
            ID listed twice, or a `preferred` that is not a mapping to grasp types.
    """
    index = read_yaml(path)
    photos: list[Photo] = []
    for i, entry in enumerate(index.get("photos") or []):
        missing = [k for k in ("id", "file", "install", "licence", "split") if k not in entry]
        if missing:
            raise ConfigError(path, f"photo {i}: missing {', '.join(missing)}")
        if entry["split"] not in SPLITS:
            raise ConfigError(path, f"photo {entry['id']}: split must be one of {SPLITS}")
        if any(p.id == entry["id"] for p in photos):
            raise ConfigError(path, f"photo {entry['id']} is listed twice")
        preferred = entry.get("preferred") or {}
        if not isinstance(preferred, dict) or any(
            not isinstance(v, str) or v not in GRASP_TYPES for v in preferred.values()
        ):
            raise ConfigError(
                path,
                f"photo {entry['id']}: preferred must map part descriptions to grasp types "
                f"({', '.join(GRASP_TYPES)})",
            )
        found, where = locate(entry)
        photos.append(
            Photo(
                id=str(entry["id"]),
                path=found,
                where=where,
                install=str(entry["install"]),
                licence=str(entry["licence"]),
                split=str(entry["split"]),
                entry=entry,
            )
        )
    return index, photos


def label_document(photo: Photo, index_path: Path, *, height: int, width: int) -> dict[str, Any]:
    """The labelme document (grasp-type labels) of one photo.

    From `labels/ID.json` beside the index, or from the package's own labelme JSON (`labelme`,
    read in place) with every shape's object label mapped through `label_map` (a shape may become
    several grasp-type shapes, or none); the mapped shapes keep labelme's points and take the
    object label as their `description`.

    Raises:
        GtdError: a label file that is not labelme JSON, a label the map does not list.
    """
    if "labelme" not in photo.entry:
        path = index_path.parent / "labels" / f"{photo.id}.json"
        return to_dict(parse_labelme(load_json(path.read_bytes(), source=path), source=path))
    source = Path(str(photo.entry["labelme"]))
    label_map = parse_label_map(photo.entry.get("label_map") or {}, source=index_path)
    theirs = parse_labelme(
        load_json(source.read_bytes(), source=source), source=source, grasp_labels=False
    )
    shapes = []
    for part, shape in enumerate(theirs.shapes):
        for grasp_type in label_map.targets(shape.label, source=source, where=f"shape {part}"):
            shapes.append(
                {
                    "label": grasp_type,
                    "points": shape.points.tolist(),
                    "group_id": part,
                    "description": shape.label,
                    "shape_type": shape.shape_type,
                    "flags": {},
                }
            )
    return {
        "version": "5.5.0",
        "flags": {},
        "shapes": shapes,
        "imagePath": f"../images/{photo.id}.png",
        "imageData": None,
        "imageHeight": height,
        "imageWidth": width,
    }


@contextmanager
def annotation_server(root: Path) -> Iterator[tuple[str, int]]:
    """gtd-annotate's server over `root`, in a thread on a free port: yields (host, port)."""
    server = make_server(root, port=0)
    thread = threading.Thread(
        target=server.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True
    )
    thread.start()
    try:
        yield "127.0.0.1", int(server.server_address[1])
    finally:
        server.shutdown()
        server.server_close()
        thread.join(timeout=5)


def put_labels(host: str, port: int, image_id: str, doc: dict[str, Any]) -> dict[str, Any]:
    """PUT one label document as the page does; the server's JSON answer.

    Raises:
        RuntimeError: any answer but 200 (its message).
    """
    conn = http.client.HTTPConnection(host, port, timeout=60)
    try:
        body = json.dumps(doc).encode()
        conn.request(
            "PUT",
            f"/api/labels/{image_id}",
            body=body,
            headers={"Content-Type": "application/json", "Origin": f"http://{host}:{port}"},
        )
        response = conn.getresponse()
        answer = json.loads(response.read())
    finally:
        conn.close()
    if response.status != 200:
        raise RuntimeError(f"{image_id}: the server answered {response.status}: {answer}")
    return dict(answer)


def build(
    out: Path, photos: Sequence[Photo], index: dict[str, Any], index_path: Path
) -> dict[str, Any]:
    """Write the dataset for `photos` (all present) into `out`; returns a summary:
    {"photos", "parts", "per_photo": {ID: parts}, "shapes", "per_type": {type: parts},
    "splits": {name: [IDs]}, "problems": [str]}."""
    create_dataset(
        out,
        DatasetInfo(
            name=str(index.get("name", out.name)),
            source="sample photos inside installed packages, labelled by hand "
            f"({index_path.name}: per-photo source and licence)",
            licence="; ".join(sorted({f"{p.id}: {p.licence}" for p in photos})),
            extra={"photos": {p.id: p.where for p in photos}},
        ),
    )
    docs = {}
    for photo in photos:
        assert photo.path is not None
        image = read_image(photo.path)  # (H, W, 3) uint8 RGB
        write_png(out / "images" / f"{photo.id}.png", image)
        docs[photo.id] = label_document(
            photo, index_path, height=image.shape[0], width=image.shape[1]
        )
    per_type = dict.fromkeys(GRASP_TYPES, 0)
    per_photo: dict[str, int] = {}
    shapes = 0
    with annotation_server(out) as (host, port):
        for image_id, doc in docs.items():
            put_labels(host, port, image_id, doc)
            found = parts(doc)
            per_photo[image_id] = len(found)
            shapes += len(doc["shapes"])
            for part in found:
                for t in part.grasp_types:
                    per_type[t] += 1
    splits = {name: [p.id for p in photos if p.split == name] for name in SPLITS}
    write_splits(out, splits)
    return {
        "photos": len(photos),
        "parts": sum(per_photo.values()),
        "per_photo": per_photo,
        "shapes": shapes,
        "per_type": per_type,
        "splits": splits,
        "problems": [str(p) for p in validate_dataset(out)],
    }


@command
def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", type=Path, required=True, help="dataset folder to write")
    parser.add_argument("--index", type=Path, default=DEFAULT_INDEX)
    parser.add_argument("--photos", help="comma-separated photo IDs (default: all)")
    args = parser.parse_args(argv)
    index, photos = read_index(args.index)
    if args.photos:
        wanted = args.photos.split(",")
        unknown = sorted(set(wanted) - {p.id for p in photos})
        if unknown:
            raise ConfigError(args.index, f"no photo {', '.join(unknown)} in the index")
        photos = [p for p in photos if p.id in wanted]
    present = [p for p in photos if p.path is not None]
    for p in photos:
        if p.path is None:
            print(f"left out {p.id}: {p.where} not found ({p.install})", file=sys.stderr)
    if not present:
        print("error: no photo of the index is installed here", file=sys.stderr)
        return 1
    summary = build(args.out, present, index, args.index)
    types = ", ".join(f"{t} {n}" for t, n in summary["per_type"].items())
    sizes = ", ".join(
        f"{name} {len(ids)} ({sum(summary['per_photo'][i] for i in ids)} parts)"
        for name, ids in summary["splits"].items()
    )
    print(
        f"{args.out}: {summary['photos']} photos, {summary['parts']} parts "
        f"({summary['shapes']} shapes); parts per type: {types}; splits by photo: {sizes}"
    )
    for problem in summary["problems"]:
        print(f"error: {problem}", file=sys.stderr)
    print(
        f"gtd-data validate: {len(summary['problems'])} problems"
        if summary["problems"]
        else "gtd-data validate: no problems"
    )
    return 1 if summary["problems"] or len(present) < len(photos) else 0


if __name__ == "__main__":
    raise SystemExit(main())
