# robotic 0.4's explicit 2 x n limits ([lo; hi], rows separated by ';') on a 3-dof agent
# (transXYPhi: x, y and a rotation the disk does not need).
Include: <arena-base.g>
Delete: pillar

egoJoint (world) { Q:[0 0 .1] }
ego (egoJoint) { shape:ssCylinder, size:[.2 .16 .02], logical:{ gripper }, joint:transXYPhi, limits:[-1.2 -1.4 -3.2; 1.8 1.0 3.2], Q:[1.2 -0.9 0], contact:1 }

goal (world) { shape:ssBox, Q:"t(-0.7 0.5 0)", size:[.3 .3 .1 .005], contact:0, logical:{ table } }
obj (world) { shape:ssBox, Q:"t(0.4 -0.8 .15)", size:[.2 .2 .2 .02], logical:{ object }, joint:rigid, contact:1 }
