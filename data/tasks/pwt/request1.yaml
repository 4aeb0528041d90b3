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
  - position_constraints:
      - link_name: left_panda_hand
        header:
          frame_id: ""
        constraint_region:
          primitives:
            - type: 2
              dimensions: [0.001]
          primitive_poses:
            - position: [-0.120037, -0.299960, 0.323459]
              orientation: [0, 0, 0, 1]
        weight: 1
      - link_name: right_panda_hand
        header:
          frame_id: ""
        constraint_region:
          primitives:
            - type: 2
              dimensions: [0.001]
          primitive_poses:
            - position: [0.139977, -0.300027, 0.303367]
              orientation: [0, 0, 0, 1]
        weight: 1
    orientation_constraints:
      - link_name: left_panda_hand
        header:
          frame_id: ""
        orientation: [0.908981140, -0.416837242, -0.000001731, -0.000000987]
        absolute_x_axis_tolerance: 0.01
        absolute_y_axis_tolerance: 0.01
        absolute_z_axis_tolerance: 0.01
        parameterization: 0
        weight: 1
      - link_name: right_panda_hand
        header:
          frame_id: ""
        orientation: [-0.434933746, 0.900462457, 0.000000083, 0.000000334]
        absolute_x_axis_tolerance: 0.01
        absolute_y_axis_tolerance: 0.01
        absolute_z_axis_tolerance: 0.01
        parameterization: 0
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
