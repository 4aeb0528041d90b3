# GPIT: gear pick and insertion into a confined machine (JIT* project task, see ../README.md).
name: gpit
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1,
      panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.04, 0.04]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms:
    - translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    twist: []
    wrench: []
robot_model_name: panda
fixed_frame_transforms:
- child_frame_id: world
  transform:
    translation: [0, 0, 0]
    rotation: [0, 0, 0, 1]
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5,
    panda_link6, panda_link7, panda_rightfinger]
  entry_values:
  - [false, true, false, false, false, true, true, false, true, true, true]
  - [true, false, false, false, false, true, true, false, true, true, true]
  - [false, false, false, true, true, true, true, false, false, false, false]
  - [false, false, true, false, true, true, true, false, false, false, false]
  - [false, false, true, true, false, true, true, false, true, false, false]
  - [true, true, true, true, true, false, true, true, true, true, true]
  - [true, true, true, true, true, true, false, true, true, true, true]
  - [false, false, false, false, false, true, true, false, true, false, false]
  - [true, true, false, false, true, true, true, true, false, true, true]
  - [true, true, false, false, false, true, true, false, true, false, true]
  - [true, true, false, false, false, true, true, false, true, true, false]
world:
  collision_objects:
  - id: bench
    primitives:
    - type: box
      dimensions: [0.9, 1.2, 0.04]
    primitive_poses:
    - position: [0.6, 0, -0.02]
      orientation: [0, 0, 0, 1]
  - id: machine_bed
    primitives:
    - type: box
      dimensions: [0.5, 0.5, 0.04]
    primitive_poses:
    - position: [0.6, 0, 0.02]
      orientation: [0, 0, 0, 1]
  - id: machine_front
    primitives:
    - type: box
      dimensions: [0.02, 0.5, 0.42]
    primitive_poses:
    - position: [0.36, 0, 0.21]
      orientation: [0, 0, 0, 1]
  - id: machine_back
    primitives:
    - type: box
      dimensions: [0.02, 0.5, 0.42]
    primitive_poses:
    - position: [0.84, 0, 0.21]
      orientation: [0, 0, 0, 1]
  - id: machine_side_left
    primitives:
    - type: box
      dimensions: [0.5, 0.02, 0.42]
    primitive_poses:
    - position: [0.6, 0.24, 0.21]
      orientation: [0, 0, 0, 1]
  - id: machine_side_right
    primitives:
    - type: box
      dimensions: [0.5, 0.02, 0.42]
    primitive_poses:
    - position: [0.6, -0.24, 0.21]
      orientation: [0, 0, 0, 1]
  - id: roof_front
    primitives:
    - type: box
      dimensions: [0.1, 0.5, 0.02]
    primitive_poses:
    - position: [0.4, 0, 0.41]
      orientation: [0, 0, 0, 1]
  - id: roof_back
    primitives:
    - type: box
      dimensions: [0.06, 0.5, 0.02]
    primitive_poses:
    - position: [0.8, 0, 0.41]
      orientation: [0, 0, 0, 1]
  - id: roof_left
    primitives:
    - type: box
      dimensions: [0.32, 0.14, 0.02]
    primitive_poses:
    - position: [0.61, 0.18, 0.41]
      orientation: [0, 0, 0, 1]
  - id: roof_right
    primitives:
    - type: box
      dimensions: [0.32, 0.14, 0.02]
    primitive_poses:
    - position: [0.61, -0.18, 0.41]
      orientation: [0, 0, 0, 1]
  - id: gear_train
    primitives:
    - type: box
      dimensions: [0.2, 0.2, 0.12]
    primitive_poses:
    - position: [0.61, 0, 0.1]
      orientation: [0, 0, 0, 1]
  - id: shaft
    primitives:
    - type: cylinder
      dimensions: [0.08, 0.006]
    primitive_poses:
    - position: [0.61, 0, 0.2]
      orientation: [0, 0, 0, 1]
  - id: gear_tray
    primitives:
    - type: box
      dimensions: [0.2, 0.16, 0.02]
    primitive_poses:
    - position: [0.2, 0.45, 0.01]
      orientation: [0, 0, 0, 1]
is_diff: false
