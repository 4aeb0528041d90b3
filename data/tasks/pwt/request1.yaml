# PWT stage 1, approach: both arms from the ready pose to pre-grasp poses over the cup (left) and the glass (right).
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
        position: -0.843587
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint2
        position: -0.245339
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint3
        position: 0.024446
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint4
        position: -2.650526
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint5
        position: 0.008841
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint6
        position: 2.405234
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint7
        position: 0.818901
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint1
        position: 0.871273
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint2
        position: -0.238785
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint3
        position: -0.015305
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint4
        position: -2.708448
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint5
        position: -0.005815
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint6
        position: 2.469681
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint7
        position: 0.746422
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
