# The same arena in the benchmark's dialect (<..> poses), for scenes that include it that way.
world { X:[0 0 .1] }
floor (world) { shape:ssBox, Q:<t(0.3 -0.2 -0.05)>, size:[3.1 2.5 .1 .04], color:[.8 .8 .8], contact:1, logical:{ table } }
wall_south (world) { shape:ssBox, Q:<t(0.3 -1.4 0.2)>, size:[3.1 .1 .4 .02], color:[.7 .5 .45], contact:1 }
wall_north (world) { shape:ssBox, Q:<t(0.3 1.0 0.2)>, size:[3.1 .1 .4 .02], color:[.7 .5 .45], contact:1 }
wall_west (world) { shape:ssBox, Q:<t(-1.2 -0.2 0.2)>, size:[.1 2.5 .4 .02], color:[.7 .5 .45], contact:1 }
wall_east (world) { shape:ssBox, Q:<t(1.8 -0.2 0.2)>, size:[.1 2.5 .4 .02], color:[.7 .5 .45], contact:1 }
camera_gl (world) { Q:<t(0 0 20) d(180 0 0 1)>, shape:camera, width:600, height:600 }
