name: path
options:
  speed: {default: 2, min: 0.5, max: 10}
sensor:
  model: vlp16
  boresight: {x: 0.1, y: -0.05, z: 0.02, roll: 1, pitch: -0.5, yaw: 1.5}
  trajectory:
    interpolation: catmull_rom
    loop: false
    path:
      - {t: 0, x: 0, y: 0, z: 1.8, yaw: 170}
      - {t: 4 / $speed, x: 4, y: 1, z: 1.8, yaw: -170, pitch: 3}
      - {t: 8 / $speed, x: 8, y: 0, z: 2.0, yaw: 90, roll: -2}
primitives:
  - {type: box, class: ground, center: [0, 0, -0.05], size: [40, 40, 0.1]}
  - {type: box, class: wall, center: [6, 5, 1], size: [4, 0.3, 2]}
