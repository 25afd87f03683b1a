# Attribute sets nested 40 deep.
world {}
egoJoint (world) { Q:[0 0 .1] }
ego (egoJoint) { shape:ssCylinder, size:[.2 .15 .02], joint:transXY, limits:[-1.5 1.5 -1.5 1.5], contact:1 }
goal (world) { shape:ssBox, Q:[0.8 0.8 0], size:[.3 .3 .1 .005], contact:0, logical:{ table } }
obj (world) { shape:ssBox, Q:[-0.5 -0.5 .15], size:[.2 .2 .2 .02], logical:{ object }, contact:1, note:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:{ a:1 } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } }
