% Exercise 20: a camera whose z-axis is world [0 1 0] and whose y-axis is world [0 0 -1].
R = oa2r([0 0 -1], [0 1 0])
q = UnitQuaternion(R)
