# oto_bench: methods other than oto on indoor stop at 2.000 x the longest oto exploration time (1989.000 s, seed 5)
sim:
  time_cap_s: 3978.000
