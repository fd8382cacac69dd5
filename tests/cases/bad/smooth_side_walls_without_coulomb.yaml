# expect: smooth_side_walls_without_coulomb.yaml:8: geometry\[0\].channel.side_walls: smooth needs walls.slip: coulomb
dimension: 3
dp: 0.05
materials: {water: {density: 1000}}
time: {end: 0.1, output_interval: 0.01}
geometry:
  - channel: {length: 0.5, width: 0.2, wall_height: 0.2, layers: 2,
              side_walls: smooth}
  - box: {min: [0, -0.1, 0], max: [0.5, 0.1, 0.1]}
    kind: fluid
    material: water
