# oto_bench: methods other than oto on garage stop at 2.000 x the longest oto exploration time (4810.320 s, seed 8)
sim:
  time_cap_s: 9620.640
