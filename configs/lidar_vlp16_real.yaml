# The real Velodyne VLP-16: 1800 azimuth steps (0.2°) at 10 Hz (~289k points/s).
lidar:
  preset: vlp16_real
