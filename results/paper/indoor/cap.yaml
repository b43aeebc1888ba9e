# oto_bench: methods other than oto on indoor stop at 2.000 x the longest oto exploration time (1807.000 s, seed 4)
sim:
  time_cap_s: 3614.000
