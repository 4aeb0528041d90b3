# DOPOT stage 1: from the ready pose down to the rope in its tray (both hands).
workspace_parameters:
  max_corner: [1.5, 1.5, 1.5]
  min_corner: [-1.5, -1.5, -1.5]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
planner_id: ""
group_name: dual_arm
num_planning_attempts: 1
max_velocity_scaling_factor: 0
allowed_planning_time: 10
goal_constraints:
  - joint_constraints:
      - joint_name: left_panda_joint1
        position: -0.982901
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint2
        position: 0.321419
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint3
        position: 0.071220
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint4
        position: -2.443222
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint5
        position: -0.061721
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint6
        position: 2.763641
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint7
        position: -0.072563
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint1
        position: 0.985946
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint2
        position: 0.321500
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint3
        position: -0.073925
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint4
        position: -2.443183
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint5
        position: 0.063987
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint6
        position: 2.763549
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint7
        position: 1.641733
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
start_state:
  joint_state:
    position: [0.000000, -0.785000, 0.000000, -2.356000, 0.000000, 1.571000, 0.785000, 0.000000, -0.785000, 0.000000, -2.356000, 0.000000, 1.571000, 0.785000, 0.04, 0.04, 0.04, 0.04]
    name: [left_panda_joint1, left_panda_joint2, left_panda_joint3, left_panda_joint4, left_panda_joint5, left_panda_joint6, left_panda_joint7, right_panda_joint1, right_panda_joint2, right_panda_joint3, right_panda_joint4, right_panda_joint5, right_panda_joint6, right_panda_joint7, left_panda_finger_joint1, left_panda_finger_joint2, right_panda_finger_joint1, right_panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
