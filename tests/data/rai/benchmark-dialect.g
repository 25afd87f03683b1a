# The benchmark's dialect: Include 'file', <..> transformations, limits as per-dof pairs.
# robotic 0.4 refuses this file (it reads <..> as a file name).
Include 'arena-base-benchmark.g'

divider (world) { shape:ssBox, Q:<t(0.3 -0.45 0.2) d(30 0 0 1)>, size:[1.2 .1 .4 .02], color:[.7 .5 .45], contact:1 }

egoJoint (world) { Q:[0 0 .1] }
ego (egoJoint) { shape:ssCylinder, size:[.2 .17 .02], color:[.97 .74 .31], logical:{ gripper }, joint:transXY, limits:[-1.2 1.8 -1.4 1.0], Q:<t(-0.8 -0.9 0)>, contact:1 }

goal (floor) { shape:ssBox, Q:<t(0.9 0.75 .05)>, size:[.3 .3 .1 .005], color:[1 .3 .3 .9], contact:0, logical:{ table } }
obj (floor) { shape:ssBox, Q:<t(-0.75 -0.7 .2)>, size:[.2 .2 .2 .02], color:[0 0 1], logical:{ object }, joint:rigid, contact:1 }
sub-goal1 (floor) { shape:ssBox, Q:<t(0.6 0.55 .05)>, size:[.1 .1 .1 .005], contact:0 }
