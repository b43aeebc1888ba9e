# Ablation: OTO (--method oto) with enclosed_cost switched off.
planner:
  oto:
    enclosed_cost: false
