# A field for LiDAR-to-INS boresight calibration as in the airborne power-line paper (§3.1): flat ground,
# buildings and free-standing walls, a car-mounted VLP-16 driven past them in two opposite passes with a
# U-turn between (an animated path). The sensor is mounted with a boresight error (the issue's
# 1.2°, −0.8°, 1.5°, 0.12 m, −0.07 m, 0.05 m by default); poses.csv holds the true platform (INS) poses,
# so georeferencing the frames with poses.csv alone shows doubled, thick walls until the boresight is
# known.
name: calibration_field
description: Flat field with buildings and walls, two opposite passes, a sensor with a boresight error
coordinates: sensor
options:
  speed: {default: 5, min: 0.5, max: 20, description: "driving speed (m/s)"}
  height: {default: 1.9, min: 0.5, max: 5, description: "sensor height of the platform above the ground (m)"}
  bore_roll: {default: 1.2, min: -10, max: 10, description: "boresight roll error (deg)"}
  bore_pitch: {default: -0.8, min: -10, max: 10, description: "boresight pitch error (deg)"}
  bore_yaw: {default: 1.5, min: -10, max: 10, description: "boresight yaw error (deg)"}
  bore_x: {default: 0.12, min: -1, max: 1, description: "lever-arm error along the platform x (m)"}
  bore_y: {default: -0.07, min: -1, max: 1, description: "lever-arm error along the platform y (m)"}
  bore_z: {default: 0.05, min: -1, max: 1, description: "lever-arm error along the platform z (m)"}
sensor:
  model: vlp16
  boresight: {x: $bore_x, y: $bore_y, z: $bore_z, roll: $bore_roll, pitch: $bore_pitch, yaw: $bore_yaw}
  trajectory:
    interpolation: catmull_rom
    # 40 m east along y = 0, a U-turn of radius 4 m, 40 m west along y = 8 (times scale with the speed).
    path:
      - {t: 0, x: -20, y: 0, z: $height, yaw: 0}
      - {t: 20 / $speed, x: 0, y: 0, z: $height, yaw: 0}
      - {t: 40 / $speed, x: 20, y: 0, z: $height, yaw: 0}
      - {t: (40 + 6.283) / $speed, x: 24, y: 4, z: $height, yaw: 90}
      - {t: (40 + 12.566) / $speed, x: 20, y: 8, z: $height, yaw: 180}
      - {t: (60 + 12.566) / $speed, x: 0, y: 8, z: $height, yaw: 180}
      - {t: (80 + 12.566) / $speed, x: -20, y: 8, z: $height, yaw: 180}
primitives:
  - {type: box, class: ground, center: [0, 4, -0.05], size: [120, 80, 0.1], reflectivity: 0.25}
  # Buildings north and south of the road, and free-standing walls at angles between the passes' views.
  - {type: box, class: structure, object: building_n1, center: [-8, 22, 4], size: [12, 8, 8]}
  - {type: box, class: structure, object: building_n2, center: [12, 20, 3], size: [8, 6, 6], rotation: [0, 0, 20]}
  - {type: box, class: structure, object: building_s1, center: [4, -15, 5], size: [14, 8, 10]}
  - {type: box, class: wall, center: [-14, -6, 1.5], size: [10, 0.3, 3]}
  - {type: box, class: wall, center: [10, 14, 1.2], size: [0.3, 8, 2.4]}
  - {type: box, class: wall, center: [-2, -8, 1.2], size: [6, 0.3, 2.4], rotation: [0, 0, 35]}
  - {type: box, class: wall, center: [28, 4, 2], size: [0.3, 16, 4]}
