# A mix, as scenes written for older robotic versions are: Include: <file> and quoted poses
# (robotic 0.4's), but the agent's limits as per-dof pairs (the benchmark's order). robotic 0.4
# loads it and reads [-1.5 1.5 -1.5 1.5] as rows, a zero-width box; subgoal reads pairs, the
# only order in which the agent's start lies inside.
Include: <arena-base.g>
Delete: pillar

egoJoint (world) { Q:"t(0.3 -0.2 .1)" }
ego (egoJoint) { shape:ssCylinder, size:[.2 .18 .02], logical:{ gripper }, joint:transXY, limits:[-1.5 1.5 -1.5 1.5], Q:[-1.0 -0.6 0], contact:1 }

goal (world) { shape:ssBox, Q:"t(1.3 0.5 0) d(45 0 0 1)", size:[.35 .35 .1 .005], contact:0, logical:{ table } }
obj (world) { shape:ssBox, Q:"t(-0.2 -0.9 .15) d(-20 0 0 1)", size:[.3 .2 .2 .02], logical:{ object }, joint:rigid, contact:1 }
block (world) { shape:ssBox, Q:"t(0.8 0.1 .15)", size:[.2 .6 .2 .02], contact:1 }
