# PWT stage 2, grasp and lift: the left arm lifts the cup, the right arm carries the glass over to the coaster.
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
        position: -0.805838
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint2
        position: -0.715599
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint3
        position: 0.099242
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint4
        position: -2.276936
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint5
        position: 0.065051
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint6
        position: 1.563807
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint7
        position: 0.829140
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint1
        position: -0.755879
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint2
        position: -0.077902
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint3
        position: 0.033167
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint4
        position: -2.530783
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint5
        position: 0.004062
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint6
        position: 2.452924
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint7
        position: 0.876532
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
start_state:
  joint_state:
    position: [-0.843587, -0.245339, 0.024446, -2.650526, 0.008841, 2.405234, 0.818901, 0.871273, -0.238785, -0.015305, -2.708448, -0.005815, 2.469681, 0.746422, 0.04, 0.04, 0.04, 0.04]
    name: [left_panda_joint1, left_panda_joint2, left_panda_joint3, left_panda_joint4, left_panda_joint5, left_panda_joint6, left_panda_joint7, right_panda_joint1, right_panda_joint2, right_panda_joint3, right_panda_joint4, right_panda_joint5, right_panda_joint6, right_panda_joint7, left_panda_finger_joint1, left_panda_finger_joint2, right_panda_finger_joint1, right_panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
