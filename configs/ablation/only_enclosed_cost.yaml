# Ablation: OTO (--method oto) with only enclosed_cost on.
planner:
  oto:
    selective_frontiers: false
    enclosed_cost: true
    path_cost: false
    direction_cost: false
    refinement: false
