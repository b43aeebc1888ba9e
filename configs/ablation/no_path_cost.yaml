# Ablation: OTO (--method oto) with path_cost switched off.
planner:
  oto:
    path_cost: false
