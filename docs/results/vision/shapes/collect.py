"""Copy a training run's small outputs beside its measurements: config.yaml, history.json,
metrics.json, test_metrics.json and the printed log without its progress bars.

    python docs/results/vision/shapes/collect.py RUN_DIR LOG NAME  -> docs/results/vision/shapes/NAME/train/
"""

import re
import shutil
import sys
from pathlib import Path

run, log, name = Path(sys.argv[1]), Path(sys.argv[2]), sys.argv[3]
out = Path(__file__).parent / name / "train"
out.mkdir(parents=True, exist_ok=True)
for f in ("config.yaml", "history.json", "metrics.json", "test_metrics.json"):
    shutil.copy(run / f, out / f)
bar = re.compile(r"^(epoch \d+ (train|val)|evaluate)\b")
lines = []
for line in log.read_text(errors="replace").splitlines():
    line = line.split("\r")[-1]  # a progress bar rewrites its line: keep the last state
    if line.strip() and not bar.match(line):
        lines.append(line)
(out / "log.txt").write_text("\n".join(lines) + "\n")
