# Ablation: OTO (--method oto) with only refinement on.
planner:
  oto:
    selective_frontiers: false
    enclosed_cost: false
    path_cost: false
    direction_cost: false
    refinement: true
