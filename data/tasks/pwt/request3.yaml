# PWT stage 3, pre-pour: the left arm brings the cup up beside the glass, past the kettle; the right arm holds the glass.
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
        position: 0.727089
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint2
        position: -0.480143
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint3
        position: -0.074888
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint4
        position: -2.468933
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint5
        position: -0.037839
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint6
        position: 1.989680
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint7
        position: 0.697800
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
        position: -2.530780
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint5
        position: 0.004062
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint6
        position: 2.452920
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
    position: [-0.805838, -0.715599, 0.099242, -2.276936, 0.065051, 1.563807, 0.829140, -0.755879, -0.077902, 0.033167, -2.530783, 0.004062, 2.452924, 0.876532, 0.04, 0.04, 0.04, 0.04]
    name: [left_panda_joint1, left_panda_joint2, left_panda_joint3, left_panda_joint4, left_panda_joint5, left_panda_joint6, left_panda_joint7, right_panda_joint1, right_panda_joint2, right_panda_joint3, right_panda_joint4, right_panda_joint5, right_panda_joint6, right_panda_joint7, left_panda_finger_joint1, left_panda_finger_joint2, right_panda_finger_joint1, right_panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
