# PWT: dual-arm five-stage pour water task (JIT* project task, see ../README.md).
name: pwt
robot_state:
  joint_state:
    name: [left_panda_joint1, left_panda_joint2, left_panda_joint3, left_panda_joint4, left_panda_joint5, left_panda_joint6,
      left_panda_joint7, left_panda_finger_joint1, left_panda_finger_joint2, right_panda_joint1, right_panda_joint2, right_panda_joint3,
      right_panda_joint4, right_panda_joint5, right_panda_joint6, right_panda_joint7, right_panda_finger_joint1, right_panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.04, 0.04, 0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.04, 0.04]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms:
    - translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    twist: []
    wrench: []
robot_model_name: two_pandas
fixed_frame_transforms:
- child_frame_id: world
  transform:
    translation: [0, 0, 0]
    rotation: [0, 0, 0, 1]
allowed_collision_matrix:
  entry_names: [left_panda_hand, left_panda_leftfinger, left_panda_link0, left_panda_link1, left_panda_link2, left_panda_link3,
    left_panda_link4, left_panda_link5, left_panda_link6, left_panda_link7, left_panda_rightfinger, right_panda_hand, right_panda_leftfinger,
    right_panda_link0, right_panda_link1, right_panda_link2, right_panda_link3, right_panda_link4, right_panda_link5, right_panda_link6,
    right_panda_link7, right_panda_rightfinger]
  entry_values:
  - [false, true, false, false, false, true, true, false, true, true, true, false, false, false, false, false, false, false,
    false, false, false, false]
  - [true, false, false, false, false, true, true, false, true, true, true, false, false, false, false, false, false, false,
    false, false, false, false]
  - [false, false, false, true, true, true, true, false, false, false, false, false, false, false, false, false, false, false,
    false, false, false, false]
  - [false, false, true, false, true, true, true, false, false, false, false, false, false, false, false, false, false, false,
    false, false, false, false]
  - [false, false, true, true, false, true, true, false, true, false, false, false, false, false, false, false, false, false,
    false, false, false, false]
  - [true, true, true, true, true, false, true, true, true, true, true, false, false, false, false, false, false, false, false,
    false, false, false]
  - [true, true, true, true, true, true, false, true, true, true, true, false, false, false, false, false, false, false, false,
    false, false, false]
  - [false, false, false, false, false, true, true, false, true, false, false, false, false, false, false, false, false, false,
    false, false, false, false]
  - [true, true, false, false, true, true, true, true, false, true, true, false, false, false, false, false, false, false,
    false, false, false, false]
  - [true, true, false, false, false, true, true, false, true, false, true, false, false, false, false, false, false, false,
    false, false, false, false]
  - [true, true, false, false, false, true, true, false, true, true, false, false, false, false, false, false, false, false,
    false, false, false, false]
  - [false, false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, true,
    true, false, true, true, true]
  - [false, false, false, false, false, false, false, false, false, false, false, true, false, false, false, false, true,
    true, false, true, true, true]
  - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, true, true,
    false, false, false, false]
  - [false, false, false, false, false, false, false, false, false, false, false, false, false, true, false, true, true, true,
    false, false, false, false]
  - [false, false, false, false, false, false, false, false, false, false, false, false, false, true, true, false, true, true,
    false, true, false, false]
  - [false, false, false, false, false, false, false, false, false, false, false, true, true, true, true, true, false, true,
    true, true, true, true]
  - [false, false, false, false, false, false, false, false, false, false, false, true, true, true, true, true, true, false,
    true, true, true, true]
  - [false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, true,
    true, false, true, false, false]
  - [false, false, false, false, false, false, false, false, false, false, false, true, true, false, false, true, true, true,
    true, false, true, true]
  - [false, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, true,
    false, true, false, true]
  - [false, false, false, false, false, false, false, false, false, false, false, true, true, false, false, false, true, true,
    false, true, true, false]
world:
  collision_objects:
  - id: table
    primitives:
    - type: box
      dimensions: [0.56, 1.3, 0.04]
    primitive_poses:
    - position: [0, 0, -0.02]
      orientation: [0, 0, 0, 1]
  - id: cup
    primitives:
    - type: cylinder
      dimensions: [0.12, 0.04]
    primitive_poses:
    - position: [-0.12, -0.3, 0.06]
      orientation: [0, 0, 0, 1]
  - id: glass
    primitives:
    - type: cylinder
      dimensions: [0.1, 0.035]
    primitive_poses:
    - position: [0.14, -0.3, 0.05]
      orientation: [0, 0, 0, 1]
  - id: coaster
    primitives:
    - type: cylinder
      dimensions: [0.008, 0.05]
    primitive_poses:
    - position: [0.03, 0.3, 0.004]
      orientation: [0, 0, 0, 1]
  - id: kettle
    primitives:
    - type: cylinder
      dimensions: [0.4, 0.06]
    primitive_poses:
    - position: [0.0, -0.05, 0.2]
      orientation: [0, 0, 0, 1]
  - id: kettle_handle
    primitives:
    - type: box
      dimensions: [0.03, 0.06, 0.16]
    primitive_poses:
    - position: [0.0, 0.03, 0.26]
      orientation: [0, 0, 0, 1]
is_diff: false
