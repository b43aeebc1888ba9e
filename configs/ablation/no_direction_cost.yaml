# Ablation: OTO (--method oto) with direction_cost switched off.
planner:
  oto:
    direction_cost: false
