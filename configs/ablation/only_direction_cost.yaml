# Ablation: OTO (--method oto) with only direction_cost on.
planner:
  oto:
    selective_frontiers: false
    enclosed_cost: false
    path_cost: false
    direction_cost: true
    refinement: false
