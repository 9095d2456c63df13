"""The paper's loop: VOCUS2 saliency picks a region of interest, the network's grasp-type maps give
the grasp type and point (Ω), and a MuJoCo planner with a multi-fingered hand searches a grasp from
that prior, compared with random normal-based sampling. Imports `gtd` and `models`.

Two halves meet only in `experiment` (and its vision-only mode, `vision_check`): `vision`
(perception: saliency, Ω, gtd-analyze) and `grasp` (planning: hands, scene, planner, baseline,
quality)."""
