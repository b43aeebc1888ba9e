# oto_bench: methods other than oto on maze stop at 2.000 x the longest oto exploration time (2545.000 s, seed 9)
sim:
  time_cap_s: 5090.000
