"""The turns' development runs side by side (README.md): ours' trials per run, summed per stage.

usage: python summary.py > summary.md   (from this folder)
"""

import csv
from pathlib import Path

MESHES = Path("../../pybullet_dev")
STAGES = {
    "oracle, K = 0 (s* alone)": ["shadow_k0_s1", "shadow_k0_s2", MESHES / "shadow_s5"],
    "oracle, K = 4": ["shadow_k4_s1", "shadow_k4_s2", "pybullet_k4_s5"],
    "oracle, K = 8": ["shadow_k8_s1", "shadow_k8_s2", "pybullet_k8_s5"],
    "oracle, K = 4, a weak held grasp ends the turn (stage 2)": [
        "shadow_weak_k4_s1",
        "shadow_weak_k4_s2",
        "pybullet_weak_k4_s5",
    ],
    "oracle, K = 0, the power fallback (stage 4)": [
        "shadow_fb_s1",
        "shadow_fb_s2",
        "pybullet_fb_s5",
    ],
    "`sim` model, K = 0": ["model_k0_s1", "model_k0_s2", MESHES / "shadow_sim_s5"],
    "`sim` model, K = 4 (stage 3)": ["model_k4_s1", "model_k4_s2", "pybullet_model_k4_s5"],
}


def ours(folder: Path | str) -> list[dict[str, str]]:
    with open(Path(folder) / "results.csv", newline="") as f:
        return [r for r in csv.DictReader(f) if r["method"] == "prior"]


def counts(rows: list[dict[str, str]]) -> str:
    held = sum(int(r["success"]) for r in rows)
    strict = sum(int(r["success_strict"]) for r in rows)
    dgb = sum(int(r["success_dgb"]) for r in rows)
    attempts = sum(int(r["attempts"]) for r in rows) / len(rows)
    return f"{held} | {strict} | {dgb} | {attempts:.2f}"


print(
    "Ours, Shadow hand: trials held / strict / DexGraspBench (counts) and mean attempts (all trials)"
)
print()
print("| run | tune, seed 1 (18) | tune, seed 2 (18) | 43 meshes, seed 5 (86) | all 122 trials |")
print("|---|---|---|---|---|")
for name, folders in STAGES.items():
    runs = [ours(f) for f in folders]
    cells = [counts(r).replace(" | ", " / ") for r in [*runs, sum(runs, [])]]
    print(f"| {name} | " + " | ".join(cells) + " |")
