% Exercise 5: a 3D rotation matrix.
R = rpy2r(0.1, 0.2, 0.3)
trplot(R, 'frame', 'R');
tranimate(R);
v = R * [1; 2; 3]
A = inv(R) * R
B = R * inv(R)
dR = det(R)
dRi = det(inv(R))
