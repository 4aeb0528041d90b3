# PWT stage 5, lower and release: the right arm lowers the glass onto the coaster; the left arm returns to the ready pose.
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
        position: 0.000000
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint2
        position: -0.785000
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint3
        position: 0.000000
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint4
        position: -2.356000
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint5
        position: 0.000000
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint6
        position: 1.571000
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: left_panda_joint7
        position: 0.785000
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint1
        position: -0.759742
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint2
        position: 0.198604
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint3
        position: 0.044662
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint4
        position: -2.438093
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint5
        position: -0.018219
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint6
        position: 2.636435
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
      - joint_name: right_panda_joint7
        position: 0.729430
        tolerance_above: 0.001
        tolerance_below: 0.001
        weight: 1
start_state:
  joint_state:
    position: [0.446260, -0.506546, 0.341452, -2.707554, -1.694531, 2.522875, 0.985864, -0.756170, -0.033091, 0.033358, -2.542732, 0.001872, 2.509653, 0.878092, 0.04, 0.04, 0.04, 0.04]
    name: [left_panda_joint1, left_panda_joint2, left_panda_joint3, left_panda_joint4, left_panda_joint5, left_panda_joint6, left_panda_joint7, right_panda_joint1, right_panda_joint2, right_panda_joint3, right_panda_joint4, right_panda_joint5, right_panda_joint6, right_panda_joint7, left_panda_finger_joint1, left_panda_finger_joint2, right_panda_finger_joint1, right_panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
