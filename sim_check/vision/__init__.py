"""Perception half of the loop: VOCUS2 saliency, the visual analysis Ω = {ROI, s*, p} and gtd-analyze.
Imports `gtd` and `models`, never `sim_check.grasp`."""
