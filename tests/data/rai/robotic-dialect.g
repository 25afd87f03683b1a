# robotic 0.4's dialect: Include: <file>, quoted transformations (t, d, E, r, q), Edit, Delete:,
# a frame defined twice, tilted shapeless frames, unknown attributes, 2 x n limits as rows.
Include: <arena-base.g>

Delete: pillar
Edit wall_east { Q:"t(1.7 -0.2 0.2)" }

divider (world) { shape:ssBox, Q:"t(0.3 -0.45 0.2) d(30 0 0 1)", size:[1.2 .1 .4 .02], color:[.7 .5 .45], contact:1, friction:.5, note:"an attribute subgoal ignores" }
post (world) { shape:ssBox, Q:"t(-0.6 0.55 0.2) E(0 0 0.4)", size:[.2 .2 .4 .03], contact:1 }
beam (world) { shape:ssBox, Q:"t(1.2 -1.05 0.2) r(0.5 0 0 1)", size:[.4 .1 .4 .02], contact:1 }
plate (world) { shape:ssBox, Q:"t(1.35 0.1 0.2) q(0.9238795325112867 0 0 0.3826834323650898)", size:[.3 .1 .4 .02], contact:1 }

egoJoint (world) { Q:[0 0 .1] }
ego (egoJoint) { shape:ssCylinder, size:[.2 .15 .02], color:[.97 .74 .31], logical:{ gripper }, joint:transXY, limits:[-1.2 -1.4 1.8 1.0], Q:[-0.8 -0.9 0], sampleUniform:1, contact:1 }

goal (world) { shape:ssBox, Q:"t(1.2 0.55 0)", size:[.3 .3 .1 .005], color:[1 .3 .3 .9], contact:0, logical:{ table } }
obj (world) { shape:ssBox, Q:"t(-0.45 -0.9 .15)", size:[.2 .2 .2 .02], color:[0 0 1], logical:{ object }, joint:rigid, contact:1 }
crate (world) { shape:ssBox, Q:"t(0.2 0.45 .15) d(15 0 0 1)", size:[.25 .2 .2 .02], color:[1 0 1], logical:{ object }, joint:rigid, contact:1, mass:100 }
sub-goal1 (world) { shape:ssBox, Q:"t(0.9 0.5 0)", size:[.1 .1 .1 .005], color:[.3 .3 .3 .9], contact:0 }

# Defined a second time, as scenes that include a base file often do; robotic keeps both.
camera_gl (world) { Q:"t(0 0 20) d(180 0 0 1)", shape:camera, width:600, height:600 }
side_camera (world) { Q:"t(3 0 2) d(60 0 1 0) d(90 0 0 1)" }
