# Velodyne HDL-64E (S2), as on the KITTI car: 64 lasers in two blocks, nominal elevations (upper block
# +2.0°…-8.33° at 1/3°, lower block -8.83°…-24.33° at 1/2°; each unit's calibration differs by up to a few
# tenths of a degree). Not a packet format LidarBench decodes: the table serves the simulator, the
# channels>=N region of interest and ring reconstruction of ring-less files (KITTI .bin).
# Upper and lower blocks fire together (two lasers per firing), 32 firings per 139 µs column.
name: hdl64e
description: Velodyne HDL-64E, 64 lasers, +2°…-24.3°, 120 m (nominal table)
kind: spinning
rate: {default: 10, min: 5, max: 15}
range: {min: 0.9, max: 120, resolution: 0.002}
firing: {sequence_us: 139.0, laser_spacing_us: 4.34, lasers_per_firing: 2}
lasers:
  - {elevation: 2.000}
  - {elevation: -8.830}
  - {elevation: 1.667}
  - {elevation: -9.330}
  - {elevation: 1.333}
  - {elevation: -9.830}
  - {elevation: 1.000}
  - {elevation: -10.330}
  - {elevation: 0.667}
  - {elevation: -10.830}
  - {elevation: 0.333}
  - {elevation: -11.330}
  - {elevation: 0.000}
  - {elevation: -11.830}
  - {elevation: -0.333}
  - {elevation: -12.330}
  - {elevation: -0.667}
  - {elevation: -12.830}
  - {elevation: -1.000}
  - {elevation: -13.330}
  - {elevation: -1.333}
  - {elevation: -13.830}
  - {elevation: -1.667}
  - {elevation: -14.330}
  - {elevation: -2.000}
  - {elevation: -14.830}
  - {elevation: -2.333}
  - {elevation: -15.330}
  - {elevation: -2.667}
  - {elevation: -15.830}
  - {elevation: -3.000}
  - {elevation: -16.330}
  - {elevation: -3.333}
  - {elevation: -16.830}
  - {elevation: -3.667}
  - {elevation: -17.330}
  - {elevation: -4.000}
  - {elevation: -17.830}
  - {elevation: -4.333}
  - {elevation: -18.330}
  - {elevation: -4.667}
  - {elevation: -18.830}
  - {elevation: -5.000}
  - {elevation: -19.330}
  - {elevation: -5.333}
  - {elevation: -19.830}
  - {elevation: -5.667}
  - {elevation: -20.330}
  - {elevation: -6.000}
  - {elevation: -20.830}
  - {elevation: -6.333}
  - {elevation: -21.330}
  - {elevation: -6.667}
  - {elevation: -21.830}
  - {elevation: -7.000}
  - {elevation: -22.330}
  - {elevation: -7.333}
  - {elevation: -22.830}
  - {elevation: -7.667}
  - {elevation: -23.330}
  - {elevation: -8.000}
  - {elevation: -23.830}
  - {elevation: -8.333}
  - {elevation: -24.330}
noise: {range_sigma: 0.02, dropout: 0.001, intensity_sigma: 1.5, detection_threshold: 0.002}
