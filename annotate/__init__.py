"""`gtd-annotate`: a local browser tool for drawing grasp-type polygons on a dataset folder.
Imports `gtd` (and `models` only for pre-annotation)."""
