"""The turns' development runs side by side (README.md): ours' trials per run, summed per stage.

usage: python summary.py > summary.md   (from this folder)
"""

import sys
from pathlib import Path

sys.path.insert(0, "..")
from stage_counts import counts, rows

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


print(
    "Ours, Shadow hand: trials held / strict / DexGraspBench (counts) and mean attempts (all trials)"
)
print()
print("| run | tune, seed 1 (18) | tune, seed 2 (18) | 43 meshes, seed 5 (86) | all 122 trials |")
print("|---|---|---|---|---|")
for name, folders in STAGES.items():
    runs = [rows(f) for f in folders]
    cells = [counts(r) for r in [*runs, [t for r in runs for t in r]]]
    print(f"| {name} | " + " | ".join(cells) + " |")
