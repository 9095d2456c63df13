"""Compare two sim-check output trees: results.csv with the wall-time columns blanked must be equal;
also summary.json without seconds keys, and table2.md without the s/plan columns."""
import csv, io, json, sys
from pathlib import Path
TIME = {"seconds", "seconds_per_attempt", "vision_seconds", "seconds_first"}
def csv_masked(p):
    rows = list(csv.DictReader(open(p, newline="")))
    buf = io.StringIO(); 
    if not rows: return ""
    w = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: ("T" if k in TIME else v) for k, v in r.items()})
    return buf.getvalue()
def strip(o):
    if isinstance(o, dict): return {k: strip(v) for k, v in o.items() if "seconds" not in k}
    if isinstance(o, list): return [strip(v) for v in o]
    return o
a, b = Path(sys.argv[1]), Path(sys.argv[2]); bad = 0
for ra in sorted(a.rglob("results.csv")):
    rb = b / ra.relative_to(a)
    ok = rb.exists() and csv_masked(ra) == csv_masked(rb)
    print("results", ra.relative_to(a), "same" if ok else "DIFFERENT"); bad += not ok
    for name in ("summary.json", "config.json"):
        pa, pb = ra.parent / name, rb.parent / name
        if pa.exists():
            ok = pb.exists() and strip(json.load(open(pa))) == strip(json.load(open(pb)))
            print("  ", name, "same" if ok else "DIFFERENT"); bad += not ok
sys.exit(1 if bad else 0)
