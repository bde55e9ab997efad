% Exercise 12: roll, pitch and yaw as symbols; the rotation, a unit z-vector transformed, and
% the angles recovered from the matrix (the pitch first).
syms r p y real
R = rpy2r(r, p, y)
z = simplify(R * [0 0 1]')
assume(p > -pi/2 & p < pi/2)
assumeAlso(r > -pi & r < pi)
assumeAlso(y > -pi & y < pi)
pitch = simplify(-asin(R(3,1)))
roll = simplify(atan2(R(3,2), R(3,3)))
yaw = simplify(atan2(R(2,1), R(1,1)))
