# GPIT: from the gear tray (gear grasped) to the insertion pose over the shaft inside the machine.
workspace_parameters:
  max_corner: [1.5, 1.5, 1.5]
  min_corner: [-1.5, -1.5, -1.5]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
planner_id: ""
group_name: panda_arm
num_planning_attempts: 1
max_velocity_scaling_factor: 0
allowed_planning_time: 10
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.123636
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: panda_joint2
        position: 0.241136
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: panda_joint3
        position: 0.132071
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: panda_joint4
        position: -1.907800
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: panda_joint5
        position: -0.037517
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: panda_joint6
        position: 2.147075
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: panda_joint7
        position: -0.760308
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
start_state:
  joint_state:
    position: [1.177971, 0.205465, -0.024292, -2.427186, 0.010164, 2.632584, 0.794637, 0.04, 0.04]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
