% Exercise 4: a 2D rotation matrix.
R = rot2(0.3)
trplot2(R, 'frame', 'R');
v = R * [1; 2]            % a vector transformed
A = inv(R) * R            % the identity
B = R * inv(R)            % the identity again: the order does not matter
dR = det(R)
dRi = det(inv(R))
