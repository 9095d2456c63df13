"""Planning half of the loop: hands, the MuJoCo trial scene, the prior-driven planner, the random
normal-based baseline and grasp quality. Imports `gtd`, never `sim_check.vision`."""
