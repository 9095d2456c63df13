"""Pool the banana runs of variants E2 (= E), F and G over development seeds 1-3."""
import csv, glob
from pathlib import Path

HERE = Path(__file__).parent
for v in ("F", "E2", "G"):
    rows = []
    for f in sorted(glob.glob(str(HERE / f"banana_v{v}_seed*" / "results.csv"))):
        rows += [r for r in csv.DictReader(open(f))]
    for m in ("prior", "baseline"):
        sel = [r for r in rows if r["method"] == m]
        if not sel: continue
        succ = [r for r in sel if r["success"] == "1"]
        att = sum(int(r["attempts"]) for r in succ) / max(1, len(succ))
        print(v, m, len(sel), "success", len(succ), "strict", sum(r["success_strict"] == "1" for r in sel), f"attempts {att:.1f}")
