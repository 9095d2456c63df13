import csv, glob, sys
from pathlib import Path
import numpy as np
sys.path.insert(0, str(Path(__file__).resolve().parents[4]))
from sim_check.experiment import summarise
from gtd.objects import YCB6
for v in ("A", "B", "C", "E"):
    rows = []
    for f in sorted(glob.glob(str(Path(__file__).parent / f"v{v}_seed*" / "results.csv"))):
        seed = f.split("seed")[-1].split("/")[0]
        for r in csv.DictReader(open(f)):
            r["trial"] = f"{seed}-{r['trial']}"
            rows.append(r)
    if not rows: continue
    s = summarise(rows, YCB6)
    for m in ("prior", "baseline"):
        a = s[m]["mean"]
        per = " ".join(f"{o[:6]}:{s[m][o]['success']*100:.0f}/{s[m][o]['success_strict']*100:.0f}/{s[m][o]['attempts_success']:.1f}" for o in YCB6)
        print(f"v{v} {m:8s} n={len([r for r in rows if r['method']==m])} success {a['success']*100:.1f} strict {a['success_strict']*100:.1f} attempts {a['attempts_success']:.1f}/{a['attempts_all']:.1f} | {per}")
