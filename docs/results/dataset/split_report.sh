#!/usr/bin/env bash
# The split report on the 6-image test dataset (tests/tiny_data.py), 4 accepted, 1 needs_review.
set -euo pipefail
export PYTHONPATH=$PWD
WORK=${1:-/tmp/split_demo}
rm -rf "$WORK" && mkdir -p "$WORK"
python - "$WORK" <<'PY'
import json, sys
from pathlib import Path
from tests.tiny_data import make_tiny_dataset
root = make_tiny_dataset(Path(sys.argv[1]) / "mugs")
for i, p in enumerate(sorted((root / "labels").glob("*.json"))):
    doc = json.loads(p.read_text())
    doc["flags"] = {"review": (["accepted"] * 4 + ["needs_review", "labelled"])[i]}
    p.write_text(json.dumps(doc))
PY
cd "$WORK"
python -m gtd.cli split mugs --status accepted --test-fraction 0.25 2>&1
python -m gtd.cli split mugs 2>&1
