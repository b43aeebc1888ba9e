# oto_bench: methods other than oto on maze stop at 2.000 x the longest oto exploration time (2155.000 s, seed 6)
sim:
  time_cap_s: 4310.000
