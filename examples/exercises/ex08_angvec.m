% Exercise 8: rotation about [2, 3, 4] by 0.5 rad, five ways, and its unit quaternion.
v = [2 3 4] / norm([2 3 4]);
theta = 0.5;
R1 = expm(skew(v * theta))
R2 = trexp(skew(v * theta))
% Rodrigues' rotation formula, coded here.
K = skew(v);
R3 = eye(3) + sin(theta) * K + (1 - cos(theta)) * K * K
R4 = t2r(angvec2tr(theta, v))
q = UnitQuaternion(R4)
qv = [q.s q.v]
