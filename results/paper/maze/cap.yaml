# oto_bench: methods other than oto on maze stop at 2.000 x the longest oto exploration time (2487.000 s, seed 1)
sim:
  time_cap_s: 4974.000
