# Franka Emika Panda, modified (Craig) DH parameters as in Franka's documentation.
# Joint limits as in the VAMP/robowflex panda_spherized.urdf (wider than the datasheet).
name: panda_dh
convention: modified
joints:
  - {name: panda_joint1, a: 0.0,     d: 0.333, alpha: 0.0,                 lower: -2.9671, upper: 2.9671}
  - {name: panda_joint2, a: 0.0,     d: 0.0,   alpha: -1.5707963267948966, lower: -1.8326, upper: 1.8326}
  - {name: panda_joint3, a: 0.0,     d: 0.316, alpha: 1.5707963267948966,  lower: -2.9671, upper: 2.9671}
  - {name: panda_joint4, a: 0.0825,  d: 0.0,   alpha: 1.5707963267948966,  lower: -3.1416, upper: 0.0873}
  - {name: panda_joint5, a: -0.0825, d: 0.384, alpha: -1.5707963267948966, lower: -2.9671, upper: 2.9671}
  - {name: panda_joint6, a: 0.0,     d: 0.0,   alpha: 1.5707963267948966,  lower: -0.0873, upper: 3.8223}
  - {name: panda_joint7, a: 0.088,   d: 0.0,   alpha: 1.5707963267948966,  lower: -2.9671, upper: 2.9671}
flange: {a: 0.0, d: 0.107, alpha: 0.0}
